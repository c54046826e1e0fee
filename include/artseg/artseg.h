/*
 * artseg: hand motion-guided articulation and segmentation estimation.
 *
 * The library's one public header. C99-compatible; every symbol carries the
 * `artseg_` prefix (types `artseg_*_t`, macros `ARTSEG_*`).
 *
 * Conventions
 *   - Coordinates are the depth camera's frame (x right, y down, z forward),
 *     in metres; angles in radians unless a name says otherwise.
 *   - Every function returns an artseg_status (ARTSEG_OK = 0) unless stated.
 *   - No function throws, aborts or keeps a pointer it was given beyond the call,
 *     unless its comment says so.
 *   - Threading: functions that take no estimator are reentrant and may be
 *     called from any thread at once.
 */
#ifndef ARTSEG_ARTSEG_H
#define ARTSEG_ARTSEG_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The one source of truth for the version (CMake reads these lines). */
#define ARTSEG_VERSION_MAJOR 0
#define ARTSEG_VERSION_MINOR 1
#define ARTSEG_VERSION_PATCH 0

#if defined(_WIN32) && defined(ARTSEG_SHARED_BUILD)
#define ARTSEG_API __declspec(dllexport)
#elif defined(__GNUC__)
#define ARTSEG_API __attribute__((visibility("default")))
#else
#define ARTSEG_API
#endif

/* ------------------------------------------------------------------------ */
/* Status codes                                                              */
/* ------------------------------------------------------------------------ */

/* Every failure a caller can act on has its own code. New codes are only ever
 * appended before ARTSEG_STATUS_COUNT, so the numbers are stable. */
typedef enum artseg_status {
  ARTSEG_OK = 0,
  ARTSEG_ERR_NULL_ARGUMENT,     /* a required pointer was NULL */
  ARTSEG_ERR_INVALID_ARGUMENT,  /* a value is out of its documented range */
  ARTSEG_ERR_INVALID_CONFIG,    /* artseg_config_validate() rejects the config */
  ARTSEG_ERR_NON_FINITE_INPUT,  /* NaN or infinity in input data */
  ARTSEG_ERR_TOO_FEW_POINTS,    /* fewer valid points than the fit needs */
  ARTSEG_ERR_DEGENERATE_MOTION, /* the input does not move enough to tell a joint */
  ARTSEG_ERR_FIT_FAILED,        /* no model could be fitted to the input */
  ARTSEG_ERR_BUFFER_TOO_SMALL,  /* a caller-supplied buffer is smaller than required */
  ARTSEG_ERR_OUT_OF_MEMORY,     /* an allocation failed */
  ARTSEG_ERR_INTERNAL,          /* a bug in artseg: please report it */
  ARTSEG_STATUS_COUNT           /* sentinel, not a status */
} artseg_status;

/* A human sentence for the status ("the input does not move enough ...").
 * Never NULL; a static string, valid for the life of the program. */
ARTSEG_API const char* artseg_status_string(artseg_status status);

/* A stable machine name for the status ("ok", "degenerate_motion", ...), as
 * written in the `status` field of artseg-result/1. Never NULL; static. */
ARTSEG_API const char* artseg_status_name(artseg_status status);

/* The library's version as "MAJOR.MINOR.PATCH". Never NULL; static. */
ARTSEG_API const char* artseg_version(void);

/* ------------------------------------------------------------------------ */
/* Joints                                                                    */
/* ------------------------------------------------------------------------ */

typedef enum artseg_joint_type {
  ARTSEG_JOINT_UNKNOWN = 0,
  ARTSEG_JOINT_PRISMATIC = 1, /* translation along a unit direction (paper Eq. 1) */
  ARTSEG_JOINT_REVOLUTE = 2   /* rotation about an axis line (paper Eqs. 2-3) */
} artseg_joint_type;

/* "prismatic", "revolute" or "unknown". Never NULL; static. */
ARTSEG_API const char* artseg_joint_type_name(artseg_joint_type type);

/* ------------------------------------------------------------------------ */
/* Configuration                                                             */
/* ------------------------------------------------------------------------ */

/* Every tunable constant of the method, named. artseg_config_default() fills
 * the defaults (the paper's and its authors' values unless a comment says why
 * not); artseg_config_validate() is the one place that checks ranges. */
typedef struct artseg_config_t {
  /* Seed of every random choice (RANSAC). Same seed and input, same output. */
  uint64_t seed;

  /* --- Trajectory fit: RANSAC line and circle (ALGORITHM.md stage 2) --- */
  /* RANSAC hypotheses per model. Default 50 (authors). Range 1..100000. */
  uint32_t ransac_iterations;
  /* Inlier distance of a point to a line or circle, m. Default 0.05 (authors). */
  double ransac_inlier_distance_m;
  /* Stop RANSAC early once this fraction of points are inliers. Default 0.9 (authors). Range (0, 1]. */
  double ransac_stop_inlier_fraction;
  /* Scale of the Cauchy loss in the circle refinement, m. Default 0.01 (authors). */
  double circle_loss_scale_m;
  /* Scale of the Cauchy loss in the line refinement, m. Default 0.01 (same as the circle). */
  double line_loss_scale_m;
  /* The paper's type rule: a circle whose swept angle exceeds this is revolute.
   * Default 30 degrees (paper SIII-A). Range (0, pi). */
  double revolute_min_swept_angle_rad;
  /* A circle with a larger radius is no real door, lid or oven door: a line. Default 1.5 m. */
  double revolute_max_radius_m;
  /* A circle with a smaller radius is no real revolute part handle path. Default 0.03 m. */
  double revolute_min_radius_m;
  /* The trajectory must span at least this distance to tell a joint. Default 0.02 m.
   * Measured robustly: the largest distance between the median of the first few
   * points and the median of any few consecutive ones (noise and one outlier
   * do not count as motion). */
  double min_motion_m;
  /* The type decision (beyond the paper's bare 30-degree rule): a straight
   * track's slow wobble (the grip slides, the arm is compliant) bends it, so the
   * circle's bow b = r (1 - cos(swept / 2)) is explained by the line model at a
   * cost of b^2 / (2 * bow_scale^2) in log-odds. Default 0.006 m (tuned on
   * simulated tracks with 1-3 cm wobble, tests/support/track_sim.hpp). */
  double revolute_bow_scale_m;
  /* The log-odds the circle must win by: revolute when
   * min(dBIC / 2, b^2 / (2 bow_scale^2)) exceeds this. Default 5. Range [0, 100]. */
  double revolute_min_log_odds;
} artseg_config_t;

/* Fills *config with the defaults. NULL is ignored. */
ARTSEG_API void artseg_config_default(artseg_config_t* config);

/* ARTSEG_OK if every field is in range, else ARTSEG_ERR_INVALID_CONFIG (or
 * ARTSEG_ERR_NULL_ARGUMENT). When message is not NULL, at most message_size
 * bytes of a NUL-terminated sentence naming the first offending field are
 * written there ("" when the config is valid). */
ARTSEG_API artseg_status artseg_config_validate(const artseg_config_t* config, char* message,
                                                size_t message_size);

/* ------------------------------------------------------------------------ */
/* Trajectory fit: joint type and axis from a 3D path (ALGORITHM.md stage 2) */
/* ------------------------------------------------------------------------ */

/* What a joint fitted to a 3D trajectory (a hand, a tracked handle, a robot's
 * end effector) looks like. */
typedef struct artseg_track_fit_t {
  artseg_joint_type type;
  /* How sure the type decision is, in [0.5, 1]: 0.5 is a coin toss. Roughly
   * calibrated on simulated hand tracks (decisions reported at 0.9-1.0 were
   * right about 95 % of the time there). */
  double type_confidence;
  /* Prismatic: the unit motion direction, oriented from the first point toward
   * the later ones. Revolute: the unit axis direction, signed by the right-hand
   * rule of the motion. */
  double axis_direction[3];
  /* Revolute: the point of the axis line closest to the origin (so that
   * direction . point = 0, paper Eq. 4). Prismatic: the fitted line's point
   * nearest the first inlier. */
  double axis_point[3];
  /* Revolute: the fitted circle's radius, m. Prismatic: 0. */
  double radius_m;
  /* The swept angle of the best circle fit about its centre, rad (reported
   * for both types: it is the quantity the paper's 30-degree rule reads). */
  double swept_angle_rad;
  /* The number of points within the inlier distance of the chosen model. */
  size_t inlier_count;
  /* Root mean square distance of the inliers to the chosen model, m. */
  double rms_residual_m;
} artseg_track_fit_t;

/* Fits a prismatic or revolute joint to point_count 3D points (x, y, z
 * interleaved, metres, in time order).
 *
 * config        the settings; NULL means artseg_config_default().
 * points_xyz    3 * point_count doubles; caller keeps ownership.
 * states_out    NULL, or room for point_count doubles: the joint state of each
 *               point relative to the first one (m for prismatic, rad for
 *               revolute; the opening motion is positive).
 * result        filled on ARTSEG_OK; left zeroed with type UNKNOWN otherwise.
 *
 * The steps: points that jump off the smooth track (a detector on the wrong
 * blob) are dropped; a line and a circle are fitted by seeded RANSAC (best
 * hypothesis kept) and refined under the Cauchy loss; the type is decided by
 * the radius bounds and the log-odds of the config's type-decision fields
 * (not by the bare swept-angle rule); the joint follows paper Eq. 4.
 * Deterministic: same config (seed) and points, bitwise the same result.
 *
 * Returns ARTSEG_ERR_NULL_ARGUMENT for a NULL result or NULL points with
 * point_count > 0, ARTSEG_ERR_INVALID_CONFIG for a config that
 * artseg_config_validate() rejects,
 * ARTSEG_ERR_TOO_FEW_POINTS for fewer than 3 points,
 * ARTSEG_ERR_NON_FINITE_INPUT for a NaN or infinite coordinate,
 * ARTSEG_ERR_DEGENERATE_MOTION when the points span less than
 * config->min_motion_m (measured robustly, see min_motion_m),
 * ARTSEG_ERR_FIT_FAILED when no model fits.
 * Allocates working memory proportional to point_count during the call (and
 * returns ARTSEG_ERR_OUT_OF_MEMORY if that fails). Reentrant. */
ARTSEG_API artseg_status artseg_fit_track(const artseg_config_t* config, const double* points_xyz,
                                          size_t point_count, double* states_out,
                                          artseg_track_fit_t* result);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ARTSEG_ARTSEG_H */
