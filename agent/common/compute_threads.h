#pragma once
// Torch's compute threads for a training run (no torch in this header).

namespace mjnav::agent {

/// Torch's intra-op threads, and, when torch runs on OpenBLAS, OpenBLAS's own pool at one
/// thread. That pool reads OMP_NUM_THREADS at start and splits its kernels by it (1 and 2
/// threads gave other weights), so it is fixed here and the weights depend on --threads only;
/// at one thread, because on top of torch's threads it oversubscribes the cores (2 cores,
/// --threads 2: stage 2 at 2,400 samples/s with OpenBLAS at 2, 5,500 at 1; docs/PERFORMANCE.md).
/// Looked up at run time: another BLAS has no such symbol.
void SetComputeThreads(int threads);

}  // namespace mjnav::agent
