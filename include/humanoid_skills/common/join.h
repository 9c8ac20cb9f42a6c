#pragma once
/// "a, b, c" from a list of names (the "known: ..." part of error messages); another separator
/// for values to type, such as a launch arg's "a,b,c".
#include <string>
#include <vector>

namespace humanoid_skills {

inline std::string joinNames(const std::vector<std::string>& names, const std::string& separator = ", ") {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

}  // namespace humanoid_skills
