#include "humanoid_skills/learning/atomic_file.h"

#include <filesystem>

#include "humanoid_skills/common/errors.h"

namespace humanoid_skills::learning {
namespace {
std::function<void(const std::string&)>& hook() {
  static std::function<void(const std::string&)> h;
  return h;
}
}  // namespace

void setBeforeRenameHook(std::function<void(const std::string& tmp)> h) { hook() = std::move(h); }

void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = path + ".tmp";
  try {
    const auto parent = std::filesystem::absolute(path).parent_path();
    std::filesystem::create_directories(parent);
    write(tmp);
    if (hook()) hook()(tmp);
    std::filesystem::rename(tmp, path);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw CheckpointError(path + ": cannot write (" + std::string(e.what()).substr(0, 300) +
                          "); check the folder exists, is writable and the disk is not full");
  }
}

}  // namespace humanoid_skills::learning
