// The benchmark's figures as a text table (against the targets) and as JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/measure.hpp"
#include "bench/scaling.hpp"

namespace artseg::bench {

std::string format_table(const std::vector<WorkloadFigures>& figures, int repetitions);
nlohmann::json figures_json(const std::vector<WorkloadFigures>& figures, const std::vector<ScalingPoint>& scaling,
                            int repetitions);

}  // namespace artseg::bench
