// Trajectory text / CSV parser: the accepted layouts and the refused lines.
#include <catch2/catch.hpp>

#include "io/trajectory_file.hpp"
#include "port_test_support.hpp"

using namespace artseg;
using Catch::Matchers::Contains;

namespace {

using Points = std::vector<std::array<double, 3>>;

Points parse(const std::string& text) { return io::parse_trajectory_text(text, "t.txt").points_m; }

std::string error(const std::string& text) {
  return test::io_error_of([&] { io::parse_trajectory_text(text, "track.txt"); });
}

const Points kThree = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}, {-0.5, 0.25, 1e-3}};

}  // namespace

TEST_CASE("trajectory: plain whitespace columns, comments and blank lines") {
  const auto trajectory = io::parse_trajectory_text(
      "# x y z in metres\n\n1 2 3\n  4\t5   6   # inline comment\n\n-0.5 +0.25 1e-3\n", "t.txt");
  CHECK(trajectory.points_m == kThree);
  CHECK(trajectory.line_numbers == std::vector<int>{3, 4, 6});
  CHECK(trajectory.interleaved_xyz() == std::vector<double>{1, 2, 3, 4, 5, 6, -0.5, 0.25, 1e-3});
}

TEST_CASE("trajectory: comma separated, CRLF line ends, no final newline") {
  CHECK(parse("1,2,3\r\n4, 5, 6\r\n-0.5,0.25,1e-3") == kThree);
  CHECK(parse("\xEF\xBB\xBFx,y,z\n1,2,3\n4,5,6\n-0.5,0.25,1e-3\n") == kThree);  // UTF-8 BOM
  CHECK(parse("1,2,3,\n4,5,6,\n-0.5,0.25,1e-3,\n") == kThree);  // trailing commas
}

TEST_CASE("trajectory: extra columns (a quaternion) are ignored") {
  CHECK(parse("1 2 3 0 0 0 1\n4 5 6 0.1 0.2 0.3 0.927\n-0.5 0.25 1e-3 0 0 0 1\n") == kThree);
}

TEST_CASE("trajectory: CSV header names the columns") {
  CHECK(parse("time,x,y,z\n0.0,1,2,3\n0.1,4,5,6\n0.2,-0.5,0.25,1e-3\n") == kThree);
  CHECK(parse("Z,Y,X\n3,2,1\n6,5,4\n1e-3,0.25,-0.5\n") == kThree);
  CHECK(parse("stamp tx ty tz qx qy qz qw\n9 1 2 3 0 0 0 1\n9 4 5 6 0 0 0 1\n9 -0.5 0.25 1e-3 0 0 0 1\n") == kThree);
  CHECK(parse("\"pos_x\",\"pos_y\",\"pos_z\"\n1,2,3\n4,5,6\n-0.5,0.25,1e-3\n") == kThree);
  CHECK(parse("# exported\nposition.x, position.y, position.z\n1,2,3\n4,5,6\n-0.5,0.25,1e-3\n") == kThree);
}

TEST_CASE("trajectory: refused input names the source, the line and the problem") {
  CHECK_THAT(error("1 2 3\n4 five 6\n"), Contains("track.txt:2") && Contains("non-numeric value \"five\" for y"));
  CHECK_THAT(error("1 2 3\n4 5\n"), Contains("track.txt:2") && Contains("has 2 columns, at least 3 needed"));
  CHECK_THAT(error("1 2 3\n\n# c\n4 5 nan\n"), Contains("track.txt:4") && Contains("\"nan\" of z is NaN or infinite"));
  CHECK_THAT(error("1 2 3\n-inf 5 6\n"), Contains("track.txt:2") && Contains("NaN or infinite"));
  CHECK_THAT(error("1 2 3\n1e999 5 6\n"), Contains("track.txt:2") && Contains("NaN or infinite"));
  CHECK_THAT(error("1,2,3\n4,,6\n"), Contains("track.txt:2") && Contains("empty value for y"));
  CHECK_THAT(error("1 2 3\n4 5 6abc\n"), Contains("track.txt:2") && Contains("non-numeric value \"6abc\""));
  CHECK_THAT(error("time,a,b,c\n0,1,2,3\n"),
             Contains("track.txt:1") && Contains("header \"time,a,b,c\" has no column named x"));
  CHECK_THAT(error("x,y,depth\n1,2,3\n"), Contains("has no column named z"));
  CHECK_THAT(error("t,x,y,z\n0,1,2\n"), Contains("track.txt:2") && Contains("at least 4 needed"));
  CHECK_THAT(error(""), Contains("track.txt") && Contains("holds no points"));
  CHECK_THAT(error("# only a comment\n\n"), Contains("holds no points"));
  CHECK_THAT(error("x y z\n"), Contains("holds no points"));
}

TEST_CASE("trajectory: unreadable files name the file") {
  CHECK_THAT(test::io_error_of([] { io::read_trajectory_file("/nonexistent/track.txt"); }),
             Contains("/nonexistent/track.txt") && Contains("cannot open"));
  CHECK_THAT(test::io_error_of([] { io::read_trajectory_file("/tmp"); }),
             Contains("/tmp") && Contains("is a folder"));
}

TEST_CASE("trajectory: the bundled drawer track reads the same as text and as CSV") {
  const std::string dir = ARTSEG_TRACKS_DIR;
  const io::Trajectory text = io::read_trajectory_file(dir + "/drawer_pull.txt");
  const io::Trajectory csv = io::read_trajectory_file(dir + "/drawer_pull.csv");
  CHECK(text.points_m.size() == 25);
  CHECK(text.points_m == csv.points_m);
  const io::Trajectory oven = io::read_trajectory_file(dir + "/oven_door_quat.txt");
  CHECK(oven.points_m.size() == 30);
  CHECK(io::read_trajectory_file(dir + "/door_arc_35deg.txt").points_m.size() == 25);
}
