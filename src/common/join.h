#pragma once
/// "a, b, c" from a list of names (the "known: ..." part of error messages).
#include <string>
#include <vector>

namespace humanoid_skills {

inline std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace humanoid_skills
