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
 *   - Bad input gives a status, never a crash: NULL where a pointer is
 *     required is ARTSEG_ERR_NULL_ARGUMENT; a size, stride or value out of its
 *     documented range is ARTSEG_ERR_INVALID_ARGUMENT (or _INVALID_CONFIG,
 *     _NON_FINITE_INPUT where stated). Buffers must really hold what their
 *     size and stride say (that cannot be checked).
 *   - Threading:
 *       - functions that take no estimator (artseg_config_default,
 *         artseg_config_validate, artseg_fit_track, artseg_memory_required,
 *         artseg_status_string, artseg_status_name, artseg_version,
 *         artseg_joint_type_name) are reentrant and may be called from any
 *         thread at once; the library has no mutable global state;
 *       - one estimator is used by one thread at a time (calls on the same
 *         estimator from two threads need the caller's lock; the estimator
 *         keeps no thread affinity, so it may move between threads);
 *       - distinct estimators are independent: used from different threads
 *         at once, each gives bitwise the results it gives alone;
 *       - a clock set with artseg_set_clock is called on the thread that
 *         calls into its estimator;
 *       - a parallel-for set with artseg_set_parallel_for may run the
 *         estimator's tasks on other threads; the results are bitwise the
 *         same for any number of tasks, and without one.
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
  ARTSEG_ERR_WRONG_CALL_ORDER,  /* e.g. a frame pushed before the background */
  ARTSEG_ERR_TOO_FEW_FRAMES,    /* fewer usable frames than an estimate needs */
  ARTSEG_ERR_NO_HAND,           /* the hand was not detected in enough frames */
  ARTSEG_ERR_NOT_CONVERGED,     /* the depth alignment did not converge (no pairs, or a non-finite result) */
  ARTSEG_ERR_NO_SEGMENTATION,   /* no moving part attached to the hand was found */
  ARTSEG_ERR_FRAME_NOT_BUFFERED, /* that frame's data is no longer held: hand it in again */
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
 * not); artseg_config_validate() is the one place that checks ranges. Every
 * loss scale (circle_, line_, icp_, hand_loss_scale_m, revolute_bow_scale_m)
 * is in [1e-6, 10] m: the losses divide by its square. */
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
  /* The paper's bare type rule: a circle whose swept angle exceeds this is
   * revolute. Default 30 degrees (paper SIII-A). Range (0, pi]. Kept for
   * callers and comparisons: the estimator decides the type by the rule of
   * revolute_bow_scale_m and revolute_min_log_odds below, not by this angle. */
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
   * cost of b^2 / (2 * bow_scale^2) in log-odds: with the default log-odds
   * margin, a circle bowing less than sqrt(10) bow_scale (4.7 mm) is a line
   * whatever its BIC. Default 0.0015 m (tuned on the simulated tracks of
   * tests/support/track_sim.hpp, hand-in-depth and tracked-handle profiles
   * alike: a larger scale, e.g. 6 mm, gains 0.5 % on the first and loses
   * 9 % on the second; tests/fit/test_type_decision.cpp). */
  double revolute_bow_scale_m;
  /* The log-odds the circle must win by: revolute when
   * min(dBIC / 2, b^2 / (2 bow_scale^2)) exceeds this. Default 5. Range [0, 100]. */
  double revolute_min_log_odds;

  /* --- Estimator (ALGORITHM.md stages 0-7); buffers are sized from these --- */
  /* Frames buffered for the alignment (paper SIV: 15). Range 2..15. */
  uint32_t max_frames;
  /* Points kept per buffered frame after voxel downsampling. Default 12000. */
  uint32_t max_points_per_frame;
  /* Alignment query points per frame (dynamic points at query_voxel_m). Default 256. */
  uint32_t max_queries_per_frame;
  /* Pushed frames remembered (hand position, state); beyond it the records are thinned. Default 4096. */
  uint32_t max_frame_records;
  /* Voxel edge of the stored clouds, m. Default 0.015. Range [0.001, 1]. */
  double cloud_voxel_m;
  /* Voxel edge of the alignment's query points, m. Default 0.05 (authors). Range [0.001, 1]. */
  double query_voxel_m;
  /* Points farther than this from the hand are not kept, m. Default 1.2. */
  double roi_radius_m;
  /* Valid depth range, m. Defaults 0.3 and 4.5 (Kinect v2). */
  double min_depth_m;
  double max_depth_m;
  /* Static pixel threshold: max(static_min_threshold_m, static_sigma_factor * sigma_z(z)).
   * Defaults 0.02 m (authors) and 3. Ranges [1e-4, 1] m and [0.01, 100]. */
  double static_min_threshold_m;
  double static_sigma_factor;
  /* The person mask is grown by this many pixels. Default 4 (authors). */
  uint32_t person_grow_px;
  /* Normals: half the smoothing window, px (authors: 10 px window), and the
   * largest depth change across it relative to depth (authors: 0.1). */
  uint32_t normal_half_window_px;
  double normal_max_depth_change;
  /* Hand keypoints: minimum confidence, minimum valid keypoints for a detected
   * hand (authors: more than 10), depth look-up window half-width px. */
  double keypoint_min_confidence;
  uint32_t hand_min_keypoints;
  uint32_t hand_depth_window_px;
  /* Eq. 6: C of the hand-distance weight, m. Default 0.2 (paper). Range [0.001, 100]. */
  double hand_weight_c_m;
  /* Alignment schedule (authors): outer iterations 10, gate 0.5 m -> 0.05 m,
   * the first 7 iterations pair only the reference and adjacent frames,
   * Cauchy scale 0.03 m; LM iterations per outer iteration 10.
   * icp_lm_cost_tolerance: an alignment LM run stops early once an accepted
   * step lowers the cost by at most this fraction of it (default 1e-9: the
   * runs take their lm_iterations). Looser is faster and changes the
   * results: on drawer_far_oblique_kinect (30 frames) one estimate took
   * 3.85 G instructions at 1e-9, 3.34 G at 1e-6 and 2.92 G at 1e-4, and both
   * moved catalog scenes' axis directions by up to 5 deg either way (README,
   * Performance). */
  uint32_t icp_iterations;
  double icp_gate_start_m;
  double icp_gate_end_m;
  uint32_t icp_local_iterations;
  double icp_loss_scale_m;
  uint32_t lm_iterations;
  double icp_lm_cost_tolerance;
  /* 1: point-to-plane residuals where a normal exists (the default); 0: the
   * paper's point-to-point Eq. 5. */
  uint32_t point_to_plane;
  /* Segmentation: tau of the first and the later passes, m (paper: 0.05, 0.03);
   * grazing limit (ray . normal above it: skipped; -0.25); normal agreement
   * (dot at most this: 1 m^2 penalty; 0.92); clustering tolerance m (0.015),
   * minimum cluster size (30 points), attachment distance to the hand m (0.15;
   * the authors use 0.10 to the true hand, but a detector's keypoints lifted
   * with depth sit up to ~10 cm off it: the wrist nearer the camera, hidden
   * fingertips on the surface behind; on the catalog 0.10 loses one door whose
   * segmented part comes within 11 cm of the hand points, and 0.15 changes
   * nothing else). */
  double segment_tau_first_m;
  double segment_tau_m;
  double segment_grazing_dot;
  double segment_normal_dot;
  double cluster_tolerance_m;
  uint32_t cluster_min_points;
  double cluster_attach_m;
  /* Refinement (Eqs. 8-10): rounds (2), lambda (0: see below), gate m 0.04 -> 0.01
   * over refine_iterations (10), at most refine_max_points segmented points per
   * round (evenly thinned), Cauchy scale of the hand term m (0.05).
   * lambda weighs the hand soft constraint (Eq. 10). The paper's 0.01 helps a
   * flat, featureless part when the 3D keypoints are rigid with the part; from
   * a real detector they are not (fingers hidden behind the handle take the
   * part's depth, the wrist the arm's), and on the scene catalog 0.01 made the
   * axis direction worse (median 5.2 deg against 0.4 deg with 0), so it is off
   * by default. */
  uint32_t refine_rounds;
  double refine_lambda;
  double refine_gate_start_m;
  double refine_gate_end_m;
  uint32_t refine_iterations;
  uint32_t refine_max_points;
  double hand_loss_scale_m;
  /* Up to this type confidence of the hand-track fit, the depth alignment
   * checks the type by fitting both through the ICP's icp_local_iterations
   * (revolute wins only with a radius within the revolute limits and a mean
   * cost below type_revolute_cost_ratio times the prismatic one there); the
   * winner alone goes on to the all-pairs iterations. Default 0.999: a near-certain hand track keeps its
   * type. On 1,800 held-out simulated tracks no wrong type reached a
   * confidence of 0.99, while the mean alignment cost can tie: it counts only
   * the pairs within the gate, so a hypothesis that explains the static scene
   * near the hand and leaves the part unmatched can cost as little as the true
   * one (an oven door, typed prismatic with the check always on). Range [0.5, 1].
   * When a frame in the alignment was pushed without a person mask, a revolute
   * hand track is not checked: the person's arm follows the hand like a
   * translation and made revolute parts prismatic (a prismatic track is still
   * checked). */
  double type_depth_check_max_confidence;
  double type_revolute_cost_ratio;
  /* A hand farther than this from the median of the last accepted hands is
   * taken as a detector jump and ignored in that frame, m. Default 0.3. */
  double hand_jump_gate_m;
  /* Frames (with a detected hand) an estimate needs at least. Default 3.
   * Range 2..15 and at most max_frames. */
  uint32_t min_frames;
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


/* ------------------------------------------------------------------------ */
/* The estimator: depth frames + hand keypoints -> joint, states, part masks */
/* ------------------------------------------------------------------------ */

/* The depth camera. Pixels are row-major; depth counts are uint16, metres =
 * count * depth_unit_m, 0 = no measurement. */
typedef struct artseg_camera_t {
  uint32_t width;
  uint32_t height;
  double fx, fy, cx, cy;
  double distortion[5]; /* Brown-Conrady k1 k2 p1 p2 k3 (OpenCV order); zeros = none */
  double depth_unit_m;  /* 0.001 for millimetres */
} artseg_camera_t;

/* Opaque. One estimator serves one manipulation; it is not thread-safe, but
 * different estimators may be used from different threads at once (see
 * Threading at the top of this header). */
typedef struct artseg_estimator artseg_estimator;

#define ARTSEG_HAND_KEYPOINTS 21
#define ARTSEG_MAX_FRAMES 15

/* Milliseconds spent per stage (0 when no clock is set). */
typedef struct artseg_timing_t {
  double push_labels_ms;   /* summed over pushes: labels */
  double push_cloud_ms;    /* back-projection, normals, voxels, tree */
  double push_total_ms;
  double initial_fit_ms;   /* estimate: hand-track fit */
  double alignment_ms;
  double segmentation_ms;
  double refinement_ms;
  double estimate_total_ms;
} artseg_timing_t;

typedef struct artseg_result_t {
  artseg_joint_type type;
  double type_confidence;   /* in [0.5, 1] */
  double axis_direction[3]; /* unit; prismatic: opening motion; revolute: right-hand rule */
  double axis_point[3];     /* revolute: axis point with direction . point = 0; prismatic: 0 */
  double range[2];          /* smallest and largest state over the pushed frames */
  double residual_m;        /* RMS alignment residual of the final refinement */
  uint32_t iterations;      /* LM iterations over all stages */
  double direction_uncertainty_deg; /* 1-sigma, from the final normal equations; 0 if they leave it undetermined */
  double point_uncertainty_m;       /* 1-sigma (revolute) */
  uint32_t frames_used;             /* buffered frames in the alignment */
  int64_t frames_used_index[ARTSEG_MAX_FRAMES]; /* their push indices, increasing */
  size_t segmented_points;          /* reference points on the part */
  artseg_timing_t timing;
} artseg_result_t;

/* Bytes an estimator needs for this config and camera (everything it will
 * ever use: no allocation happens after artseg_create). 0 when the config or
 * camera is invalid or NULL, or when the count does not fit size_t (a 32-bit
 * size_t with a huge camera). The camera is valid with 1 <= width, height <=
 * 16384, finite intrinsics, fx, fy > 0, finite distortion and
 * 0 < depth_unit_m < 1. */
ARTSEG_API size_t artseg_memory_required(const artseg_config_t* config,
                                         const artseg_camera_t* camera);

/* Creates an estimator in buffer (at least artseg_memory_required bytes, any
 * alignment; the caller keeps ownership and must keep it alive and untouched
 * until artseg_destroy), or, with buffer NULL, in one allocation of its own.
 * The estimator first writes most of its memory while the first frames are
 * pushed: where page faults matter (they cost microseconds each on a virtual
 * machine), give it a buffer already touched, or one backed by huge pages
 * (the CLI asks Linux for transparent huge pages: port/app/estimator_memory).
 * config NULL means the defaults. *estimator_out is set on ARTSEG_OK.
 * Errors: ARTSEG_ERR_NULL_ARGUMENT, ARTSEG_ERR_INVALID_CONFIG,
 * ARTSEG_ERR_INVALID_ARGUMENT (camera; also, beyond what
 * artseg_memory_required checks, a camera whose ray through some pixel is
 * more than 89.4 degrees off the optical axis (|x/z| or |y/z| > 100), or
 * whose distortion cannot be undone there (the inverse must map back to the
 * pixel within 0.01 px)),
 * ARTSEG_ERR_BUFFER_TOO_SMALL (checked first),
 * ARTSEG_ERR_OUT_OF_MEMORY (also when the bytes needed do not fit size_t). */
ARTSEG_API artseg_status artseg_create(const artseg_config_t* config, const artseg_camera_t* camera,
                                       void* buffer, size_t buffer_bytes,
                                       artseg_estimator** estimator_out);

/* Frees what artseg_create allocated (nothing when the caller gave the
 * buffer). NULL is ignored. */
ARTSEG_API void artseg_destroy(artseg_estimator* estimator);

/* A clock for the per-stage timing: now_s(user) returns seconds from any
 * fixed origin. NULL disables timing. The port layer offers a POSIX one. */
ARTSEG_API artseg_status artseg_set_clock(artseg_estimator* estimator, double (*now_s)(void* user),
                                          void* user);

/* A parallel-for the platform provides, for the estimator's nearest-neighbour
 * searches (the alignment's pairs in every ICP iteration, the segmentation's
 * candidate test, the refinement's pairs). run(user, task_count, task,
 * context) must call task(context, i) exactly once for every i in
 * [0, task_count), on any threads in any order or at once, and return only
 * when every call has returned; task_count is at most max_tasks. The tasks
 * only read the estimator and write disjoint parts of its buffers, so the
 * result, states and masks are bitwise those of the serial search (the pairs
 * are gathered in the serial order), whatever the number of tasks. run NULL
 * (the default) or max_tasks 1: the search runs on the calling thread.
 * ARTSEG_ERR_NULL_ARGUMENT for a NULL estimator, ARTSEG_ERR_INVALID_ARGUMENT
 * for max_tasks outside [1, ARTSEG_MAX_TASKS] (the setting is then unchanged).
 * The tasks never throw; run must not let its own exceptions reach the library.
 * The port layer offers a thread pool (port/threads/thread_pool.hpp). */
#define ARTSEG_MAX_TASKS 64
typedef void (*artseg_task_fn)(void* context, uint32_t task_index);
typedef void (*artseg_parallel_for_fn)(void* user, uint32_t task_count, artseg_task_fn task, void* context);
ARTSEG_API artseg_status artseg_set_parallel_for(artseg_estimator* estimator, artseg_parallel_for_fn run,
                                                 void* user, uint32_t max_tasks);

/* The scene before the manipulation, nobody in view, the part at state 0.
 * depth: height rows of stride_px >= width counts; copied, caller keeps it.
 * Every stride argument of the estimator (stride_px, mask_stride, out_stride)
 * is in elements, must be >= width, and the last row's offset in bytes must
 * fit size_t: ARTSEG_ERR_INVALID_ARGUMENT otherwise (nothing is read).
 * Setting it again starts a new manipulation (frames are forgotten). */
ARTSEG_API artseg_status artseg_set_background(artseg_estimator* estimator, const uint16_t* depth,
                                               size_t stride_px);

/* One frame of the manipulation, in time order. keypoints: NULL (no
 * detection) or 63 floats, 21 x (u, v, confidence) in depth pixels, OpenPose
 * hand order. A keypoint whose u, v or confidence is NaN or infinite, whose
 * confidence is below keypoint_min_confidence (0 or negative included), or
 * that lies outside the image, is "not detected" (no error: detectors emit
 * such points); the hand needs hand_min_keypoints detected ones.
 * person_mask: NULL or height rows of mask_stride bytes, non-zero = person
 * (mask_stride is ignored when person_mask is NULL). timestamp_s is
 * informational. All inputs are copied. Returns ARTSEG_ERR_WRONG_CALL_ORDER
 * before a background, ARTSEG_ERR_INVALID_ARGUMENT for a bad stride; a
 * refused frame is not counted. A frame whose hand is not detected is still
 * counted (and gets a state from its neighbours), but is not buffered. */
ARTSEG_API artseg_status artseg_push_frame(artseg_estimator* estimator, const uint16_t* depth,
                                           size_t stride_px, const float* keypoints,
                                           const uint8_t* person_mask, size_t mask_stride,
                                           double timestamp_s);

/* Frames pushed since the background. */
ARTSEG_API size_t artseg_frame_count(const artseg_estimator* estimator);

/* Estimates from the frames pushed so far (callable any time; it allocates
 * nothing). On ARTSEG_OK fills *result; otherwise *result is zeroed with type
 * UNKNOWN, but for result->timing (the stages' times up to the failure).
 * Errors: ARTSEG_ERR_WRONG_CALL_ORDER (no background),
 * ARTSEG_ERR_TOO_FEW_FRAMES, ARTSEG_ERR_NO_HAND, ARTSEG_ERR_DEGENERATE_MOTION,
 * ARTSEG_ERR_NOT_CONVERGED (the alignment made no pairs, or its residual,
 * uncertainty, type confidence, axis or a frame's state is not finite: never
 * an OK result with a NaN), ARTSEG_ERR_NO_SEGMENTATION. */
ARTSEG_API artseg_status artseg_estimate(artseg_estimator* estimator, artseg_result_t* result);

/* The joint state of pushed frame frame_index (0 = the first after the
 * background) from the last successful estimate: the aligned state for a
 * buffered frame, else one from its hand position under the joint.
 * ARTSEG_ERR_WRONG_CALL_ORDER without a successful estimate,
 * ARTSEG_ERR_INVALID_ARGUMENT past the frames pushed, and
 * ARTSEG_ERR_FRAME_NOT_BUFFERED for a frame whose record was thinned out
 * (streams longer than max_frame_records keep every 2nd, 4th, ... frame). */
ARTSEG_API artseg_status artseg_frame_state(const artseg_estimator* estimator, size_t frame_index,
                                            double* state_out);

/* The part mask (255 = part, 0 = not) of pushed frame frame_index from the last
 * estimate, into height rows of mask_stride bytes. Buffered frames only:
 * ARTSEG_ERR_FRAME_NOT_BUFFERED otherwise (use artseg_mask_from_depth).
 * For a revolute joint the mask is drawn at the state, within 12 degrees of
 * the frame's state, that the frame's depth agrees with clearly best (the
 * state of an unbuffered frame is only interpolated from its hand); the
 * reported state (artseg_frame_state, result.json) is not changed by it. */
ARTSEG_API artseg_status artseg_frame_mask(artseg_estimator* estimator, size_t frame_index,
                                           uint8_t* mask_out, size_t mask_stride);

/* The part mask of a frame handed in again (depth, optional person mask, and
 * its state from artseg_frame_state), for frames no longer buffered.
 * ARTSEG_ERR_NON_FINITE_INPUT for a NaN or infinite state. */
ARTSEG_API artseg_status artseg_mask_from_depth(artseg_estimator* estimator, const uint16_t* depth,
                                                size_t stride_px, const uint8_t* person_mask,
                                                size_t mask_stride, double state,
                                                uint8_t* mask_out, size_t out_stride);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ARTSEG_ARTSEG_H */
