#include "engine/sources/ini_file.h"

#include <fstream>

namespace sherlock {
namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

Result<std::map<std::string, std::string>> ReadIniFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFound("cannot open '" + path + "'");
  std::map<std::string, std::string> values;
  std::string line, section;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == ';' || t[0] == '#') continue;
    if (t.front() == '[') {
      if (t.back() != ']') {
        return InvalidArgument(path + ":" + std::to_string(line_number) + ": unclosed section '" +
                               t + "'");
      }
      section = Trim(t.substr(1, t.size() - 2));
      continue;
    }
    const size_t eq = t.find('=');
    if (eq == std::string::npos) {
      return InvalidArgument(path + ":" + std::to_string(line_number) +
                             ": expected key=value, found '" + t + "'");
    }
    values[section + "." + Trim(t.substr(0, eq))] = Trim(t.substr(eq + 1));
  }
  return values;
}

}  // namespace sherlock
