// Common utilities: malloc tuning of tensor-heavy processes.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

#include "common/malloc_tuning.h"

using namespace humanoid_skills;

TEST(MallocTuning, LargeBlocksComeFromTheHeapAndStayThere) {
  ASSERT_TRUE(keepLargeBlocksInHeap());
  constexpr std::size_t kBlock = 16u << 20;  // a weight-gradient-sized block (paper MLP: ~9 MB)
  const struct mallinfo2 before = mallinfo2();
  char* volatile p = static_cast<char*>(std::malloc(kBlock));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, kBlock);
  const struct mallinfo2 during = mallinfo2();
  // glibc's default (128 KB threshold) would serve it from a fresh mmap: hblkhd would grow by 16 MB.
  EXPECT_LT(during.hblkhd - before.hblkhd, std::size_t{1} << 20);
  EXPECT_GE(during.arena - before.arena + (before.fordblks - during.fordblks), kBlock / 2);
  std::free(p);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.arena, during.arena);            // not trimmed back to the kernel
  EXPECT_GE(after.fordblks, during.fordblks + kBlock / 2);  // the block is free in the heap, for reuse
}
