#include "core/json_writer.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

namespace salto {

namespace {
void write_string(std::ostream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    switch (c) {
    case '"':
      out << "\\\"";
      break;
    case '\\':
      out << "\\\\";
      break;
    case '\n':
      out << "\\n";
      break;
    case '\t':
      out << "\\t";
      break;
    default:
      if (static_cast<unsigned char>(c) < 0x20)
        out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
      else
        out << c;
    }
  }
  out << '"';
}
} // namespace

void write_json(std::ostream& out, const toml::value& v, int indent) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string end_pad(static_cast<std::size_t>(indent), ' ');
  if (v.is_table()) {
    std::vector<std::string> keys;
    for (const auto& kv : v.as_table())
      keys.push_back(kv.first);
    std::sort(keys.begin(), keys.end());
    out << "{";
    for (std::size_t n = 0; n < keys.size(); ++n) {
      out << (n ? ",\n" : "\n") << pad;
      write_string(out, keys[n]);
      out << ": ";
      write_json(out, v.as_table().at(keys[n]), indent + 2);
    }
    out << (keys.empty() ? "}" : "\n" + end_pad + "}");
  } else if (v.is_array()) {
    out << "[";
    const auto& a = v.as_array();
    for (std::size_t n = 0; n < a.size(); ++n) {
      if (n) out << ", ";
      write_json(out, a[n], indent + 2);
    }
    out << "]";
  } else if (v.is_floating()) {
    const double x = v.as_floating();
    if (std::isfinite(x))
      out << std::setprecision(12) << x;
    else
      out << "null";
  } else if (v.is_integer()) {
    out << v.as_integer();
  } else if (v.is_boolean()) {
    out << (v.as_boolean() ? "true" : "false");
  } else if (v.is_string()) {
    write_string(out, v.as_string().str);
  } else {
    out << "null";
  }
}

} // namespace salto
