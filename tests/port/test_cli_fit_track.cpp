// Runs the built `artseg fit-track` on the bundled trajectories
// (fixtures/tracks/README.md): exit codes, the JSON on stdout, the messages on
// stderr, and the fitted joints against the values the tracks were generated with.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using Catch::Matchers::Contains;
using Json = nlohmann::json;
using artseg::test::CliRun;
using artseg::test::quoted;
using artseg::test::run_cli;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string track(const std::string& name) { return std::string(ARTSEG_TRACKS_DIR) + "/" + name; }

std::array<double, 3> vec3(const Json& value) {
  REQUIRE(value.is_array());
  REQUIRE(value.size() == 3);
  return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

std::array<double, 3> normalized(std::array<double, 3> v) {
  const double n = norm(v);
  for (double& c : v) c /= n;
  return v;
}

// Angle between two directions, degrees (signed directions: 180 for opposite).
double angle_deg(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double cosine = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (norm(a) * norm(b));
  return std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / kPi;
}

// Distance from point p to the line through a along unit d.
double line_distance(const std::array<double, 3>& p, const std::array<double, 3>& a,
                     const std::array<double, 3>& d) {
  const std::array<double, 3> r = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const std::array<double, 3> cross = {r[1] * d[2] - r[2] * d[1], r[2] * d[0] - r[0] * d[2],
                                       r[0] * d[1] - r[1] * d[0]};
  return norm(cross);
}

void check_common_members(const Json& j, size_t point_count) {
  CHECK(j.at("format") == "artseg-track-fit/1");
  CHECK(j.at("status") == "ok");
  CHECK(j.at("point_count") == point_count);
  CHECK(j.at("states").size() == point_count);
  CHECK(j.at("inlier_count").get<size_t>() <= point_count);
  CHECK(j.at("type_confidence").get<double>() >= 0.5);
  CHECK(j.at("type_confidence").get<double>() <= 1.0);
  CHECK(j.at("rms_residual_m").get<double>() >= 0.0);
  CHECK(std::fabs(norm(vec3(j.at("axis").at("direction"))) - 1.0) < 1e-9);
}

}  // namespace

// Tolerances: stated before the first run, from the noise of each track (σ per
// coordinate, see README.md) and its length; not tuned to the fitter's output.
TEST_CASE("fit-track: the cabinet door arc (README quick start) is revolute") {
  const CliRun run = run_cli("fit-track " + quoted(track("door_arc_35deg.txt")));
  INFO("stderr: " << run.err);
  REQUIRE(run.exit_code == 0);
  const Json j = run.json();
  check_common_members(j, 25);
  CHECK(j.at("type") == "revolute");
  CHECK(angle_deg(vec3(j.at("axis").at("direction")), {0.0, -1.0, 0.0}) < 10.0);
  CHECK(line_distance({0.30, 0.0, 2.00}, vec3(j.at("axis").at("point")),
                      vec3(j.at("axis").at("direction"))) < 0.05);
  CHECK(std::fabs(j.at("radius_m").get<double>() - 0.45) < 0.05);
  CHECK(j.at("swept_angle_deg").get<double>() > 30.0);
  CHECK(std::fabs(j.at("states").front().get<double>()) < 0.02);
  CHECK(std::fabs(j.at("states").back().get<double>() - 35.0 * kPi / 180.0) < 5.0 * kPi / 180.0);
}

TEST_CASE("fit-track: the drawer pull is prismatic, as text and as CSV") {
  const CliRun text = run_cli("fit-track " + quoted(track("drawer_pull.txt")));
  INFO("stderr: " << text.err);
  REQUIRE(text.exit_code == 0);
  const Json j = text.json();
  check_common_members(j, 25);
  CHECK(j.at("type") == "prismatic");
  CHECK(angle_deg(vec3(j.at("axis").at("direction")), normalized({0.1, -0.15, -1.0})) < 3.0);
  CHECK(std::fabs(j.at("states").back().get<double>() - 0.30) < 0.01);
  CHECK(std::fabs(j.at("states").front().get<double>()) < 0.01);

  const CliRun csv = run_cli("fit-track " + quoted(track("drawer_pull.csv")));
  REQUIRE(csv.exit_code == 0);
  CHECK(csv.json() == j);  // the same points give the same answer
}

TEST_CASE("fit-track: the oven door with a quaternion column is revolute about +x") {
  const CliRun run = run_cli("fit-track " + quoted(track("oven_door_quat.txt")));
  INFO("stderr: " << run.err);
  REQUIRE(run.exit_code == 0);
  const Json j = run.json();
  check_common_members(j, 30);
  CHECK(j.at("type") == "revolute");
  CHECK(angle_deg(vec3(j.at("axis").at("direction")), {1.0, 0.0, 0.0}) < 5.0);
  CHECK(line_distance({0.0, 0.50, 2.00}, vec3(j.at("axis").at("point")),
                      vec3(j.at("axis").at("direction"))) < 0.03);
  CHECK(std::fabs(j.at("radius_m").get<double>() - 0.40) < 0.03);
  CHECK(std::fabs(j.at("states").back().get<double>() - 70.0 * kPi / 180.0) < 4.0 * kPi / 180.0);
}

TEST_CASE("fit-track: --pretty indents the same JSON; --config-seed is deterministic") {
  const CliRun plain = run_cli("fit-track " + quoted(track("door_arc_35deg.txt")));
  const CliRun pretty = run_cli("fit-track --pretty " + quoted(track("door_arc_35deg.txt")));
  REQUIRE(plain.exit_code == 0);
  REQUIRE(pretty.exit_code == 0);
  CHECK(pretty.json() == plain.json());
  CHECK(std::count(plain.out.begin(), plain.out.end(), '\n') == 1);
  CHECK(std::count(pretty.out.begin(), pretty.out.end(), '\n') > 10);
  const CliRun seeded1 = run_cli("fit-track --config-seed 12345 " + quoted(track("door_arc_35deg.txt")));
  const CliRun seeded2 = run_cli("fit-track --config-seed 12345 " + quoted(track("door_arc_35deg.txt")));
  REQUIRE(seeded1.exit_code == 0);
  CHECK(seeded1.out == seeded2.out);
  CHECK(seeded1.json().at("type") == "revolute");
}

TEST_CASE("fit-track: parse errors exit 1 naming the file and the line") {
  const auto check_parse_error = [](const std::string& name, const std::string& line, const std::string& problem) {
    const CliRun run = run_cli("fit-track " + quoted(track(name)));
    INFO(name << " stderr: " << run.err);
    CHECK(run.exit_code == 1);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Contains(name + ":" + line + ":") && Contains(problem));
  };
  check_parse_error("bad_non_numeric.txt", "4", "non-numeric value \"abc\" for y");
  check_parse_error("bad_nan.txt", "5", "NaN or infinite");
  check_parse_error("bad_columns.txt", "3", "has 2 columns");
  check_parse_error("bad_header.csv", "1", "has no column named x");
}

TEST_CASE("fit-track: fit failures exit 1 with status JSON on stdout and a message on stderr") {
  const auto check_fit_failure = [](const std::string& name, const std::string& status) {
    const CliRun run = run_cli("fit-track " + quoted(track(name)));
    INFO(name << " stdout: " << run.out << " stderr: " << run.err);
    CHECK(run.exit_code == 1);
    const Json j = run.json();
    CHECK(j.at("format") == "artseg-track-fit/1");
    CHECK(j.at("status") == status);
    CHECK_FALSE(j.at("message").get<std::string>().empty());
    CHECK_THAT(run.err, Contains(name) && Contains(status));
  };
  check_fit_failure("bad_two_points.txt", "too_few_points");
  check_fit_failure("bad_static.txt", "degenerate_motion");
}

TEST_CASE("fit-track: an unreadable file exits 1 naming it") {
  const CliRun missing = run_cli("fit-track /nonexistent/track.txt");
  CHECK(missing.exit_code == 1);
  CHECK(missing.out.empty());
  CHECK_THAT(missing.err, Contains("/nonexistent/track.txt") && Contains("cannot open"));
  const CliRun folder = run_cli("fit-track " + quoted(ARTSEG_TRACKS_DIR));
  CHECK(folder.exit_code == 1);
  CHECK_THAT(folder.err, Contains("is a folder"));
}

TEST_CASE("fit-track: usage errors exit 2") {
  CHECK(run_cli("fit-track").exit_code == 2);
  CHECK(run_cli("fit-track --no-such-option " + quoted(track("drawer_pull.txt"))).exit_code == 2);
  CHECK(run_cli("fit-track --config-seed abc " + quoted(track("drawer_pull.txt"))).exit_code == 2);
  CHECK(run_cli("fit-track --config-seed -1 " + quoted(track("drawer_pull.txt"))).exit_code == 2);
  CHECK(run_cli("fit-track --config-seed 18446744073709551616 " + quoted(track("drawer_pull.txt"))).exit_code == 2);
  CHECK(run_cli("fit-track --config-seed 12x " + quoted(track("drawer_pull.txt"))).exit_code == 2);
  // The largest seed is a seed.
  CHECK(run_cli("fit-track --config-seed 18446744073709551615 " + quoted(track("bad_two_points.txt"))).exit_code == 1);
  CHECK(run_cli("fit-track " + quoted(track("drawer_pull.txt")) + " extra_argument").exit_code == 2);
}
