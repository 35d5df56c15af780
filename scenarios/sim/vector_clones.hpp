#pragma once
// RAILDYN_VECTOR_CLONES before a function compiles it twice, for AVX2 and for the
// baseline x86-64 (SSE2), and the loader picks one for the machine (GCC's
// target_clones, an ifunc): the build stays portable and the vectors get twice as
// wide where the CPU has them. Only for element-wise loops (each result the same
// products and sums, in the same order, in either width): then the clones agree bit
// for bit. Never for reductions (a wider sum rounds differently); FMA is not enabled,
// so nothing is contracted. Other compilers and architectures: one plain version.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RAILDYN_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RAILDYN_VECTOR_CLONES
#endif
