#include "io/trajectory_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace artseg::io {
namespace {

constexpr size_t kAxes = 3;

// Header names accepted for the x column; y and z are the same with the axis letter changed.
constexpr const char* kXColumnNames[] = {"x", "tx", "pos_x", "position_x", "p_x", "px",
                                         "pos.x", "position.x"};

std::string trim(const std::string& text) {
  const auto is_space = [](unsigned char c) { return std::isspace(c) != 0; };
  const auto begin = std::find_if_not(text.begin(), text.end(), is_space);
  const auto end = std::find_if_not(text.rbegin(), text.rend(), is_space).base();
  return begin < end ? std::string(begin, end) : std::string();
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Fields of a line: comma separated if it holds a comma (each field trimmed,
// empty fields kept so that they are reported), else whitespace separated.
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  if (line.find(',') != std::string::npos) {
    size_t start = 0;
    for (;;) {
      const size_t comma = line.find(',', start);
      fields.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (!fields.empty() && fields.back().empty()) fields.pop_back();  // a trailing comma
    return fields;
  }
  size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && std::isspace(static_cast<unsigned char>(line[k])) != 0) ++k;
    const size_t start = k;
    while (k < line.size() && std::isspace(static_cast<unsigned char>(line[k])) == 0) ++k;
    if (k > start) fields.push_back(line.substr(start, k - start));
  }
  return fields;
}

enum class NumberKind { kFinite, kNotFinite, kNotANumber };

NumberKind parse_number(const std::string& field, double& value) {
  std::string text = field;
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || end != last || error != std::errc()) {
    // from_chars rejects out-of-range values (1e999): infinity for our purpose.
    if (error == std::errc::result_out_of_range && end == last) return NumberKind::kNotFinite;
    return NumberKind::kNotANumber;
  }
  return std::isfinite(value) ? NumberKind::kFinite : NumberKind::kNotFinite;
}

bool starts_with_number(const std::vector<std::string>& fields) {
  double ignored = 0.0;
  return !fields.empty() && parse_number(fields[0], ignored) != NumberKind::kNotANumber;
}

std::string unquote(const std::string& field) {
  std::string name = trim(field);
  if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'') && name.back() == name.front()) {
    name = name.substr(1, name.size() - 2);
  }
  return lower(trim(name));
}

std::optional<size_t> find_column(const std::vector<std::string>& header, char axis) {
  for (const char* x_name : kXColumnNames) {
    std::string name = x_name;
    std::replace(name.begin(), name.end(), 'x', axis);
    for (size_t k = 0; k < header.size(); ++k) {
      if (unquote(header[k]) == name) return k;
    }
  }
  return std::nullopt;
}

std::string where(const std::string& source, int line) { return source + ":" + std::to_string(line); }

}  // namespace

std::vector<double> Trajectory::interleaved_xyz() const {
  std::vector<double> xyz;
  xyz.reserve(kAxes * points_m.size());
  for (const auto& p : points_m) xyz.insert(xyz.end(), p.begin(), p.end());
  return xyz;
}

Trajectory parse_trajectory_text(const std::string& text, const std::string& source) {
  Trajectory trajectory;
  std::array<size_t, kAxes> columns = {0, 1, 2};
  bool first_data_line = true;
  int line_number = 0;
  constexpr const char* kUtf8Bom = "\xEF\xBB\xBF";
  size_t start = text.compare(0, 3, kUtf8Bom) == 0 ? 3 : 0;
  while (start < text.size()) {
    const size_t newline = text.find('\n', start);
    std::string line = text.substr(start, newline == std::string::npos ? std::string::npos : newline - start);
    start = newline == std::string::npos ? text.size() : newline + 1;
    ++line_number;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> fields = split_fields(line);
    if (fields.empty()) continue;

    if (first_data_line) {
      first_data_line = false;
      if (!starts_with_number(fields)) {  // a CSV header
        for (size_t axis = 0; axis < kAxes; ++axis) {
          const std::optional<size_t> column = find_column(fields, "xyz"[axis]);
          if (!column) {
            throw IoError(where(source, line_number),
                          std::string("header \"") + trim(line) + "\" has no column named " + "xyz"[axis] +
                              " (also accepted: t" + "xyz"[axis] + ", pos_" + "xyz"[axis] + ", position_" +
                              "xyz"[axis] + ")");
          }
          columns[axis] = *column;
        }
        continue;
      }
    }

    const size_t needed = *std::max_element(columns.begin(), columns.end()) + 1;
    if (fields.size() < needed) {
      throw IoError(where(source, line_number), "has " + std::to_string(fields.size()) +
                                                    (fields.size() == 1 ? " column" : " columns") +
                                                    ", at least " + std::to_string(needed) + " needed (x y z)");
    }
    std::array<double, kAxes> point{};
    for (size_t axis = 0; axis < kAxes; ++axis) {
      const std::string& field = fields[columns[axis]];
      switch (parse_number(field, point[axis])) {
        case NumberKind::kFinite: break;
        case NumberKind::kNotFinite:
          throw IoError(where(source, line_number), std::string("value \"") + field + "\" of " + "xyz"[axis] +
                                                        " is NaN or infinite");
        case NumberKind::kNotANumber:
          throw IoError(where(source, line_number),
                        field.empty() ? std::string("empty value for ") + "xyz"[axis]
                                      : std::string("non-numeric value \"") + field + "\" for " + "xyz"[axis]);
      }
    }
    trajectory.points_m.push_back(point);
    trajectory.line_numbers.push_back(line_number);
  }
  if (trajectory.points_m.empty()) throw IoError(source, "holds no points (expected lines of x y z in metres)");
  return trajectory;
}

Trajectory read_trajectory_file(const std::string& path) {
  return parse_trajectory_text(read_file_text(path), path);
}

}  // namespace artseg::io
