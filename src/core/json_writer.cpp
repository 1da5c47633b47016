#include "core/json_writer.hpp"

#include <nlohmann/json.hpp>

namespace salto {

namespace {
nlohmann::json to_json(const toml::value& v) {
  if (v.is_table()) {
    nlohmann::json t = nlohmann::json::object();
    for (const auto& [key, value] : v.as_table())
      t[key] = to_json(value);
    return t;
  }
  if (v.is_array()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& item : v.as_array())
      a.push_back(to_json(item));
    return a;
  }
  if (v.is_floating()) return v.as_floating(); // NaN and inf are written as null
  if (v.is_integer()) return v.as_integer();
  if (v.is_boolean()) return v.as_boolean();
  if (v.is_string()) return v.as_string().str;
  return nullptr; // dates and times do not occur in summaries
}
} // namespace

void write_json(std::ostream& out, const toml::value& v) {
  out << to_json(v).dump(2);
}

} // namespace salto
