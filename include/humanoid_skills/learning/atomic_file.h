#pragma once
/// Atomic file writes: the content goes to `path`.tmp, then one rename replaces `path`, so a reader
/// (or a crash midway) sees either the old file or the new one, never half of one.
#include <functional>
#include <string>

namespace humanoid_skills::learning {

/// Calls write(tmp_path) to fill the temp file, then renames it over `path`; creates the parent
/// folder. Throws CheckpointError naming the file on an I/O error (the temp file is removed).
void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write);

/// Tests only: called with the temp path after it is written and before the rename (a crash
/// there must leave the previous file intact). Empty by default.
void setBeforeRenameHook(std::function<void(const std::string& tmp)> hook);

}  // namespace humanoid_skills::learning
