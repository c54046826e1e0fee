// artseg_bench: the estimator's speed and memory on rendered catalog recordings
// (issue 5). One thread. `artseg_bench --help` lists the options; the README's
// Performance section shows the command and the latest table.
#include <algorithm>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/callgrind.hpp"
#include "bench/core_run.hpp"
#include "bench/measure.hpp"
#include "bench/output_compare.hpp"
#include "bench/plot.hpp"
#include "bench/qemu_count.hpp"
#include "bench/report.hpp"
#include "bench/scaling.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"
#include "io/recording_paths.hpp"

namespace {

using namespace artseg;
using namespace artseg::bench;

struct Options {
  std::vector<std::string> scenes{"drawer_far_oblique_kinect", "lid_chest_above_kinect"};
  std::string scenes_dir = ARTSEG_BENCH_SCENE_DIR;
  std::string work_dir = ARTSEG_BENCH_WORK_DIR;
  std::string artseg_exe = ARTSEG_BENCH_CLI_PATH;
  std::vector<std::string> sensors{"kinect", "azure"};
  std::vector<int> frames{30, 300};
  int repetitions = 5;
  int scaling_repetitions = 3;
  bool scaling = false;
  std::vector<size_t> push_counts{30, 100, 300, 1000, 2000};
  std::vector<double> voxels_m{0.01, 0.015, 0.02, 0.03};
  std::string csv_path, plot_path;
  bool json = false;
  bool smoke = false;
  bool callgrind = false;
  uint32_t threads = 1;  // > 1: the 1-thread against n-thread wall-clock comparison
  std::string callgrind_child;  // internal: the region to collect in this run
  std::string qemu_aarch64_artseg;  // the aarch64 `artseg` binary to count under qemu-aarch64
};

std::string sensor_name(const std::string& label) { return label == "azure" ? kAzureSensor : kKinectV2Sensor; }

LoadedWorkload load(const Options& o, const std::string& scene, const std::string& sensor, int frames) {
  const WorkloadSpec spec{scene, sensor_name(sensor), frames};
  std::cerr << "artseg_bench: " << spec.stem() << "\n";
  return load_workload(ensure_workload(o.scenes_dir, o.work_dir, spec), spec);
}

// Under valgrind: one run of the first scene's 30-frame Kinect v2 workload.
int callgrind_child(const Options& o) {
  const LoadedWorkload w = load(o, o.scenes.front(), "kinect", o.frames.front());
  CoreRunOptions options;
  options.masks = false;
  options.instrument =
      o.callgrind_child == "push" ? CoreRunOptions::Instrument::kPush : CoreRunOptions::Instrument::kEstimate;
  const CoreRun run = run_core(w, options);
  return run.create_status == ARTSEG_OK ? 0 : 1;
}

int callgrind_parent(const Options& o, const std::string& self) {
  const std::vector<std::string> args{self, "--scene", o.scenes.front(), "--frames", std::to_string(o.frames.front()),
                                      "--work", o.work_dir, "--scenes-dir", o.scenes_dir};
  // Render first (outside valgrind).
  load(o, o.scenes.front(), "kinect", o.frames.front());
  for (const char* region : {"push", "estimate"}) {
    const std::string out = io::join_path(o.work_dir, std::string("callgrind.") + region + ".out");
    const CallgrindCount c = run_callgrind(region, args, out);
    if (!c.error.empty()) {
      std::cerr << "artseg_bench: callgrind " << region << ": " << c.error << "\n";
      return 1;
    }
    std::cout << "callgrind " << o.scenes.front() << " kinect " << o.frames.front() << " frames, " << region
              << ": " << c.instructions << " instructions (" << out << ")\n";
  }
  return 0;
}

// The whole `artseg estimate` run of the first scene's Kinect v2 recording:
// the aarch64 binary's instructions under qemu-aarch64 (the plugin), the x86-64
// binary's under callgrind, and how far apart the two builds' outputs are.
int qemu_parent(const Options& o) {
  const LoadedWorkload w = load(o, o.scenes.front(), "kinect", o.frames.front());
  const std::string arm_out = io::join_path(o.work_dir, "qemu-out-aarch64");
  const std::string x86_out = io::join_path(o.work_dir, "qemu-out-x86-64");
  const auto estimate_command = [&](const std::string& exe, const std::string& out) {
    return std::vector<std::string>{exe, "estimate", w.dir, "--out", out, "--quiet", "--no-timing"};
  };
  const std::string label = w.spec.stem();
  const QemuCount arm = count_under_qemu("qemu-aarch64", "/usr/aarch64-linux-gnu", ARTSEG_BENCH_QEMU_PLUGIN,
                                         estimate_command(o.qemu_aarch64_artseg, arm_out),
                                         io::join_path(o.work_dir, "qemu-aarch64.count"));
  if (!arm.error.empty()) {
    std::cerr << "artseg_bench: qemu-aarch64: " << arm.error << "\n";
    return 1;
  }
  std::cout << "aarch64 (qemu-aarch64 + plugin), artseg estimate " << label << ": " << arm.instructions
            << " instructions\n";
  if (o.artseg_exe.empty()) return 0;
  const CallgrindCount x86 = run_callgrind_whole(estimate_command(o.artseg_exe, x86_out),
                                                 io::join_path(o.work_dir, "callgrind.cli.out"));
  if (!x86.error.empty()) {
    std::cerr << "artseg_bench: callgrind: " << x86.error << "\n";
    return 1;
  }
  const double ratio = static_cast<double>(arm.instructions) / static_cast<double>(x86.instructions);
  std::cout << "x86-64 (callgrind), artseg estimate " << label << ": " << x86.instructions
            << " instructions; aarch64 / x86-64 = " << ratio << "\n";
  const OutputComparison same = compare_outputs(arm_out, x86_out);
  std::cout << "the two builds' outputs: result.json ";
  if (same.result_same_shape) {
    std::cout << "the same fields, numbers within " << std::scientific << std::setprecision(2)
              << same.result_max_difference << std::defaultfloat;
  } else {
    std::cout << "with different fields";
  }
  std::cout << "; masks identical " << same.masks_identical << " of " << same.masks << "\n";
  return 0;
}

int run(const Options& o) {
  std::vector<WorkloadFigures> figures;
  MeasureOptions measure;
  measure.repetitions = o.repetitions;
  measure.threads = o.threads;
  measure.artseg_exe = o.artseg_exe;
  measure.out_dir = io::join_path(o.work_dir, "cli-out");
  for (const std::string& scene : o.scenes) {
    for (const std::string& sensor : o.sensors) {
      for (int frames : o.frames) {
        const LoadedWorkload w = load(o, scene, sensor, frames);
        measure.end_to_end = frames <= 30;  // the end-to-end target is for 30 frames
        figures.push_back(measure_workload(w, measure));
      }
    }
  }
  std::vector<ScalingPoint> scaling;
  if (o.scaling) {
    const std::string& scene = o.scenes.front();
    const LoadedWorkload long_run = load(o, scene, "kinect", 300);
    scaling = sweep_frames(long_run, o.push_counts, o.scaling_repetitions);
    const LoadedWorkload kinect = load(o, scene, "kinect", 30);
    const std::vector<ScalingPoint> voxel = sweep_voxel(kinect, o.voxels_m, o.scaling_repetitions);
    scaling.insert(scaling.end(), voxel.begin(), voxel.end());
    scaling.push_back(resolution_point(kinect, o.scaling_repetitions));
    scaling.push_back(resolution_point(load(o, scene, "azure", 30), o.scaling_repetitions));
    if (!o.csv_path.empty()) io::write_file_atomic(o.csv_path, scaling_csv(scaling));
    if (!o.plot_path.empty()) {
      std::vector<Panel> panels(3);
      panels[0] = Panel{"Cost vs frames pushed (" + scene + ", Kinect v2)", "frames pushed", "ms", true, {}};
      panels[1] = Panel{"Cost vs points per frame (voxel 30..10 mm)", "stored points per frame", "ms", false, {}};
      panels[2] = Panel{"Cost vs image resolution (30 frames)", "pixels per image", "ms", false, {}};
      for (const char* sweep : {"frames", "voxel", "resolution"}) {
        Series push{"push_frame ms per frame", {}, {}, 0x1f77b4};
        Series estimate{"estimate ms", {}, {}, 0xd62728};
        // Drawn in the order of x (the voxel sweep's point counts need not
        // fall as the voxel grows: the cloud's capacity coarsens it).
        std::vector<ScalingPoint> points;
        for (const ScalingPoint& p : scaling) {
          if (p.sweep == sweep) points.push_back(p);
        }
        std::stable_sort(points.begin(), points.end(),
                         [](const ScalingPoint& a, const ScalingPoint& b) { return a.x < b.x; });
        for (const ScalingPoint& p : points) {
          push.x.push_back(p.x);
          push.y.push_back(p.push_ms_per_frame);
          estimate.x.push_back(p.x);
          estimate.y.push_back(p.estimate_ms);
        }
        Panel& panel = panels[std::string(sweep) == "frames" ? 0 : std::string(sweep) == "voxel" ? 1 : 2];
        panel.series = {push, estimate};
      }
      write_plot(o.plot_path, panels);
    }
  }
  if (o.json) {
    std::cout << figures_json(figures, scaling, o.repetitions).dump(2) << "\n";
  } else {
    std::cout << format_table(figures, o.repetitions);
    if (!scaling.empty()) std::cout << "\nScaling (CSV):\n" << scaling_csv(scaling);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"artseg_bench: the estimator's speed and memory on rendered catalog recordings"};
  app.add_option("--scene", o.scenes, "catalog scene stems (repeatable)");
  app.add_option("--scenes-dir", o.scenes_dir, "the scene catalog folder");
  app.add_option("--work", o.work_dir, "folder for the derived scenes and their renders (cached)");
  app.add_option("--artseg", o.artseg_exe, "the artseg CLI, run as a child for wall time and peak RSS ('' = skip)");
  app.add_option("--sensor", o.sensors, "kinect and/or azure")->check(CLI::IsMember({"kinect", "azure"}));
  app.add_option("--frames", o.frames, "frame counts of the rendered recordings")->check(CLI::Range(3, 1000));
  app.add_option("--reps", o.repetitions, "repetitions (median and spread)")->check(CLI::Range(1, 1000));
  app.add_flag("--scaling", o.scaling, "also sweep frames pushed, points per frame and resolution");
  app.add_option("--scaling-reps", o.scaling_repetitions, "repetitions per scaling point")->check(CLI::Range(1, 1000));
  app.add_option("--push-counts", o.push_counts, "frames pushed in the scaling sweep");
  app.add_option("--csv", o.csv_path, "write the scaling figures as CSV");
  app.add_option("--plot", o.plot_path, "write the scaling plot (PNG)");
  app.add_flag("--json", o.json, "JSON on stdout instead of the table");
  app.add_option("--threads", o.threads,
                 "also time the estimate on the wall clock with the search on this many threads against one")
      ->check(CLI::Range(1u, static_cast<unsigned>(ARTSEG_MAX_TASKS)));
  app.add_flag("--smoke", o.smoke, "a quick check: 1 repetition of a short Kinect v2 recording, no scaling");
  app.add_flag("--callgrind", o.callgrind,
               "instruction counts of the pushes and of one estimate under valgrind's callgrind");
  app.add_option("--callgrind-child", o.callgrind_child, "internal")->group("");
  app.add_option("--qemu-aarch64", o.qemu_aarch64_artseg,
                 "the aarch64 artseg binary (preset aarch64-cli): its instructions on the first scene's Kinect v2 "
                 "recording under qemu-aarch64, against the x86-64 binary's (--artseg) under callgrind");
  CLI11_PARSE(app, argc, argv);
  if (o.smoke) {
    o.scenes.resize(1);
    o.sensors = {"kinect"};
    o.frames = {8};
    o.repetitions = 1;
    o.scaling = false;
  }
  try {
    if (!o.callgrind_child.empty()) return callgrind_child(o);
    if (o.callgrind) return callgrind_parent(o, argv[0]);
    if (!o.qemu_aarch64_artseg.empty()) return qemu_parent(o);
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "artseg_bench: error: " << e.what() << "\n";
    return 1;
  }
}
