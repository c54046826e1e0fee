// The status table: one row per artseg_status, in enum order.
#include <cstddef>

#include "artseg/artseg.h"

namespace {

struct StatusText {
  artseg_status status;
  const char* name;
  const char* sentence;
};

constexpr StatusText kStatusTable[] = {
    {ARTSEG_OK, "ok", "success"},
    {ARTSEG_ERR_NULL_ARGUMENT, "null_argument", "a required pointer argument was NULL"},
    {ARTSEG_ERR_INVALID_ARGUMENT, "invalid_argument", "an argument is out of its documented range"},
    {ARTSEG_ERR_INVALID_CONFIG, "invalid_config", "a configuration value is out of range"},
    {ARTSEG_ERR_NON_FINITE_INPUT, "non_finite_input", "the input contains NaN or infinite values"},
    {ARTSEG_ERR_TOO_FEW_POINTS, "too_few_points", "there are fewer valid points than the fit needs"},
    {ARTSEG_ERR_DEGENERATE_MOTION, "degenerate_motion",
     "the input does not move enough to tell a joint"},
    {ARTSEG_ERR_FIT_FAILED, "fit_failed", "no joint model could be fitted to the input"},
    {ARTSEG_ERR_BUFFER_TOO_SMALL, "buffer_too_small",
     "a caller-supplied buffer is smaller than required"},
    {ARTSEG_ERR_OUT_OF_MEMORY, "out_of_memory", "a memory allocation failed"},
    {ARTSEG_ERR_INTERNAL, "internal_error", "an internal error occurred (a bug in artseg)"},
    {ARTSEG_ERR_WRONG_CALL_ORDER, "wrong_call_order",
     "the call came out of order (set the background before pushing frames)"},
    {ARTSEG_ERR_TOO_FEW_FRAMES, "too_few_frames", "fewer usable frames than an estimate needs"},
    {ARTSEG_ERR_NO_HAND, "no_hand", "the hand was not detected in enough frames"},
    {ARTSEG_ERR_NOT_CONVERGED, "not_converged", "the depth alignment did not converge (no pairs, or a non-finite result)"},
    {ARTSEG_ERR_NO_SEGMENTATION, "no_segmentation",
     "no moving part attached to the hand was found"},
    {ARTSEG_ERR_FRAME_NOT_BUFFERED, "frame_not_buffered",
     "that frame is no longer buffered: hand its depth in again"},
};

static_assert(sizeof(kStatusTable) / sizeof(kStatusTable[0]) == ARTSEG_STATUS_COUNT,
              "every artseg_status needs a row in kStatusTable");

constexpr bool table_in_enum_order() {
  for (std::size_t i = 0; i < sizeof(kStatusTable) / sizeof(kStatusTable[0]); ++i) {
    if (static_cast<std::size_t>(kStatusTable[i].status) != i) return false;
  }
  return true;
}
static_assert(table_in_enum_order(), "kStatusTable rows must follow the enum order");

const StatusText* lookup(artseg_status status) {
  const int index = static_cast<int>(status);
  if (index < 0 || index >= static_cast<int>(ARTSEG_STATUS_COUNT)) return nullptr;
  return &kStatusTable[index];
}

}  // namespace

extern "C" const char* artseg_status_string(artseg_status status) {
  const StatusText* row = lookup(status);
  return row != nullptr ? row->sentence : "unknown status code";
}

extern "C" const char* artseg_status_name(artseg_status status) {
  const StatusText* row = lookup(status);
  return row != nullptr ? row->name : "unknown_status";
}

extern "C" const char* artseg_joint_type_name(artseg_joint_type type) {
  switch (type) {
    case ARTSEG_JOINT_PRISMATIC: return "prismatic";
    case ARTSEG_JOINT_REVOLUTE: return "revolute";
    case ARTSEG_JOINT_UNKNOWN: break;
  }
  return "unknown";
}

#define ARTSEG_STR2(x) #x
#define ARTSEG_STR(x) ARTSEG_STR2(x)
extern "C" const char* artseg_version(void) {
  return ARTSEG_STR(ARTSEG_VERSION_MAJOR) "." ARTSEG_STR(ARTSEG_VERSION_MINOR) "." ARTSEG_STR(
      ARTSEG_VERSION_PATCH);
}
