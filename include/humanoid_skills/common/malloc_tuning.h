#pragma once
// glibc malloc settings for processes that churn through large tensors (the PPO update).
//
// glibc serves blocks above its mmap threshold with fresh mmap'd pages and gives the top of the
// heap back to the kernel once more than the trim threshold is free. An update frees and
// reallocates weight-sized gradients and activations (up to ~9 MB for the paper-size MLP) every
// mini-batch, so by default it keeps paying page faults on new pages; with both thresholds fixed
// high the blocks stay in the heap and are reused (bench/ppo_update: ~20 % less time per update
// on this machine, docs/training.md).

namespace humanoid_skills {

/// Serves blocks up to 32 MB (glibc's maximum mmap threshold on 64-bit) from the heap and never
/// trims it below 1 GB of free top. Process-wide; call once at start-up, before the first large
/// allocation. Returns false when glibc refused a setting (the process then runs with defaults).
bool keepLargeBlocksInHeap();

}  // namespace humanoid_skills
