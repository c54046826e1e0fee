#include "io/json_fields.hpp"

#include <cmath>
#include <limits>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace artseg::io {

Json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw IoError(source, std::string("not valid JSON: ") + e.what());
  } catch (const Json::exception& e) {  // e.g. out_of_range: a number like 1e999
    throw IoError(source, std::string("JSON cannot be read: ") + e.what());
  }
}

Json read_json_file(const std::string& path) { return parse_json_text(read_file_text(path), path); }

void write_json_file(const std::string& path, const Json& value) {
  std::string text;
  try {
    text = value.dump(2) + "\n";
  } catch (const Json::exception& e) {
    throw IoError(path, std::string("cannot serialise JSON: ") + e.what());
  }
  write_file_atomic(path, text);
}

JsonPlace JsonPlace::member(const std::string& key) const {
  return JsonPlace{source, path.empty() ? key : path + "." + key};
}

JsonPlace JsonPlace::element(size_t index) const {
  return JsonPlace{source, path + "[" + std::to_string(index) + "]"};
}

void JsonPlace::fail(const std::string& problem) const {
  throw IoError(source, (path.empty() ? std::string("top level") : path) + ": " + problem);
}

std::string json_type_name(const Json& value) {
  if (value.is_number()) return "number";
  return value.type_name();
}

void require_object(const Json& value, const JsonPlace& place) {
  if (!value.is_object()) place.fail("expected an object, got " + json_type_name(value));
}

const Json& require_member(const Json& object, const std::string& key, const JsonPlace& place) {
  const Json* found = find_member(object, key, place);
  if (found == nullptr) place.member(key).fail("missing required member");
  return *found;
}

const Json* find_member(const Json& object, const std::string& key, const JsonPlace& place) {
  require_object(object, place);
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

double as_finite_number(const Json& value, const JsonPlace& place) {
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    place.fail("expected a number, got the string \"" + text + "\"");
  }
  if (!value.is_number()) place.fail("expected a number, got " + json_type_name(value));
  const double number = value.get<double>();
  if (!std::isfinite(number)) place.fail("number is not finite");
  return number;
}

int as_int(const Json& value, const JsonPlace& place) {
  if (!value.is_number()) place.fail("expected an integer, got " + json_type_name(value));
  // 512.0 is accepted (some writers emit every number as a float); 512.5 is not.
  const double number = value.get<double>();
  if (!std::isfinite(number) || std::floor(number) != number) {
    place.fail("expected an integer, got " + value.dump());
  }
  if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max()) {
    place.fail("integer out of range");
  }
  return value.is_number_float() ? static_cast<int>(number) : static_cast<int>(value.get<long long>());
}

std::string as_string(const Json& value, const JsonPlace& place) {
  if (!value.is_string()) place.fail("expected a string, got " + json_type_name(value));
  return value.get<std::string>();
}

std::vector<double> as_number_array(const Json& value, const JsonPlace& place) {
  if (!value.is_array()) place.fail("expected an array, got " + json_type_name(value));
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (size_t k = 0; k < value.size(); ++k) numbers.push_back(as_finite_number(value[k], place.element(k)));
  return numbers;
}

std::array<double, 3> as_vec3(const Json& value, const JsonPlace& place) {
  const std::vector<double> numbers = as_number_array(value, place);
  if (numbers.size() != 3) {
    place.fail("expected 3 numbers, got " + std::to_string(numbers.size()));
  }
  return {numbers[0], numbers[1], numbers[2]};
}

std::vector<int> as_int_array(const Json& value, const JsonPlace& place) {
  if (!value.is_array()) place.fail("expected an array, got " + json_type_name(value));
  std::vector<int> numbers;
  numbers.reserve(value.size());
  for (size_t k = 0; k < value.size(); ++k) numbers.push_back(as_int(value[k], place.element(k)));
  return numbers;
}

double get_number(const Json& object, const std::string& key, const JsonPlace& place) {
  return as_finite_number(require_member(object, key, place), place.member(key));
}

std::optional<double> get_optional_number(const Json& object, const std::string& key,
                                          const JsonPlace& place) {
  const Json* found = find_member(object, key, place);
  if (found == nullptr || found->is_null()) return std::nullopt;
  return as_finite_number(*found, place.member(key));
}

int get_int(const Json& object, const std::string& key, const JsonPlace& place) {
  return as_int(require_member(object, key, place), place.member(key));
}

std::string get_string(const Json& object, const std::string& key, const JsonPlace& place) {
  return as_string(require_member(object, key, place), place.member(key));
}

std::optional<std::string> get_optional_string(const Json& object, const std::string& key,
                                               const JsonPlace& place) {
  const Json* found = find_member(object, key, place);
  if (found == nullptr || found->is_null()) return std::nullopt;
  return as_string(*found, place.member(key));
}

double require_finite_for_writing(double value, const std::string& path, const std::string& what) {
  if (!std::isfinite(value)) throw IoError(path, "refusing to write non-finite " + what);
  return value;
}

}  // namespace artseg::io
