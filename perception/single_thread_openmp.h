// Determinism of Open3D's OpenMP regions. Open3D 0.16 runs several algorithms (the ICP
// correspondence search, RANSAC plane segmentation, normal estimation) in `omp parallel` regions
// whose threads merge partial results in an `omp critical` section or draw from one shared random
// engine, so their results change with thread timing. Those regions carry no num_threads clause:
// they use the calling thread's OpenMP nthreads ICV, so omp_set_num_threads(1) on this thread
// makes them sequential. Open3D offers no switch of its own (utility::EstimateMaxThreads() only
// honours OMP_NUM_THREADS, a process-wide environment variable). The runtime called must be the
// one libOpen3D.so uses, GNU libgomp (libgomp.so.1): the two standard entry points are declared
// here rather than taken from <omp.h> with -fopenmp, because clang (the asan preset) would then
// link its own libomp, a second runtime whose settings Open3D never reads;
// perception/CMakeLists.txt links libgomp.so.1 explicitly for both compilers.
#pragma once

extern "C" {
void omp_set_num_threads(int num_threads);  ///< GNU libgomp: this thread's nthreads ICV
int omp_get_max_threads(void);              ///< GNU libgomp: this thread's nthreads ICV
}

namespace vtr {

/// Runs the OpenMP regions started from this thread on one thread while alive; restores the
/// calling thread's previous setting afterwards (also when the guarded code throws).
class SingleThreadOpenMp {
 public:
  SingleThreadOpenMp() : previous_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThreadOpenMp() { omp_set_num_threads(previous_); }
  SingleThreadOpenMp(const SingleThreadOpenMp&) = delete;
  SingleThreadOpenMp& operator=(const SingleThreadOpenMp&) = delete;

 private:
  int previous_;  ///< the nthreads ICV before, threads
};

}  // namespace vtr
