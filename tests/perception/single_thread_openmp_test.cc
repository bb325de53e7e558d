// perception/single_thread_openmp.h: while a guard lives, this thread's OpenMP regions use one
// thread (libgomp's nthreads ICV, read back); the previous setting returns when it ends, also
// when the guarded code throws, and guards nest.
#include "perception/single_thread_openmp.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vtr {
namespace single_thread_openmp_test {

TEST(SingleThreadOpenMp, OneThreadWhileAliveThenThePreviousSetting) {
  omp_set_num_threads(3);
  {
    const SingleThreadOpenMp outer;
    EXPECT_EQ(omp_get_max_threads(), 1);
    {
      const SingleThreadOpenMp inner;
      EXPECT_EQ(omp_get_max_threads(), 1);
    }
    EXPECT_EQ(omp_get_max_threads(), 1);
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
  try {
    const SingleThreadOpenMp guard;
    throw std::runtime_error("guarded code failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
}

}  // namespace single_thread_openmp_test
}  // namespace vtr
