// Checked access to JSON members: every failure is an IoError naming the file
// and the member ("recording.json: camera.fx: expected a number, got string").
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace artseg::io {

using Json = nlohmann::json;

// Parses text; IoError "<source>: not valid JSON: ..." on a syntax error.
Json parse_json_text(const std::string& text, const std::string& source);
// Reads and parses a file; IoError if it is missing, unreadable or not JSON.
Json read_json_file(const std::string& path);
// Serialises (2-space indent, trailing newline) and writes atomically.
void write_json_file(const std::string& path, const Json& value);

// Where in which file a member is: `source` is the file, `path` the dotted
// member path so far ("" at the top).
struct JsonPlace {
  const std::string& source;
  std::string path;
  JsonPlace member(const std::string& key) const;
  JsonPlace element(size_t index) const;
  [[noreturn]] void fail(const std::string& problem) const;
};

// The JSON type's name as a sentence word ("string", "array", ...).
std::string json_type_name(const Json& value);

void require_object(const Json& value, const JsonPlace& place);
// The member, or IoError "missing required member" if absent.
const Json& require_member(const Json& object, const std::string& key, const JsonPlace& place);
// Pointer to the member, or nullptr if absent (the object itself must be an object).
const Json* find_member(const Json& object, const std::string& key, const JsonPlace& place);

double as_finite_number(const Json& value, const JsonPlace& place);
int as_int(const Json& value, const JsonPlace& place);
std::string as_string(const Json& value, const JsonPlace& place);
std::vector<double> as_number_array(const Json& value, const JsonPlace& place);
std::array<double, 3> as_vec3(const Json& value, const JsonPlace& place);
std::vector<int> as_int_array(const Json& value, const JsonPlace& place);

double get_number(const Json& object, const std::string& key, const JsonPlace& place);
std::optional<double> get_optional_number(const Json& object, const std::string& key,
                                          const JsonPlace& place);
int get_int(const Json& object, const std::string& key, const JsonPlace& place);
std::string get_string(const Json& object, const std::string& key, const JsonPlace& place);
std::optional<std::string> get_optional_string(const Json& object, const std::string& key,
                                               const JsonPlace& place);

// IoError if the number is NaN or infinite (JSON cannot hold them: refuse to write them).
double require_finite_for_writing(double value, const std::string& path, const std::string& what);

}  // namespace artseg::io
