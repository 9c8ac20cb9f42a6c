#include "humanoid_skills/common/malloc_tuning.h"

#include <malloc.h>

namespace humanoid_skills {

bool keepLargeBlocksInHeap() {
  // Setting either threshold also switches off glibc's dynamic threshold adjustment.
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1;
  return mmap_ok && trim_ok;
}

}  // namespace humanoid_skills
