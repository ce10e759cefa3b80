/* Loops over the rays of a packet that the compiler vectorizes.
 *
 * Such a loop repeats, lane by lane, the operations of a scalar routine so
 * that its verdicts are the scalar routine's bit for bit (IEEE arithmetic
 * is the same in every lane; contraction into fma is turned off for the
 * whole library in CMakeLists.txt, since it could fuse the two copies of a
 * formula differently).  Baseline x86-64 has only 2 doubles per vector
 * register: where the toolchain can pick a version at load time (GNU ifunc:
 * gcc or clang on x86-64 Linux), RT_VECTOR_CLONES also builds AVX2 and
 * AVX-512 copies of the function and the CPU's best one is called.  The
 * results are the same on every CPU: only the width changes.  (clang cannot
 * combine target_clones with hidden visibility: use it on static
 * functions.) */
#ifndef RT_CORE_VECTOR_H
#define RT_CORE_VECTOR_H

/* ThreadSanitizer instruments the load-time resolver, which then runs
 * before its runtime is set up and crashes: no copies under TSan. */
#if defined(__has_feature)
#  if __has_feature(thread_sanitizer) && !defined(RT_NO_VECTOR_CLONES)
#    define RT_NO_VECTOR_CLONES
#  endif
#endif
#if defined(__SANITIZE_THREAD__) && !defined(RT_NO_VECTOR_CLONES)
#  define RT_NO_VECTOR_CLONES
#endif

#if defined(__has_attribute)
#  if __has_attribute(target_clones) && defined(__x86_64__) && defined(__linux__) && \
      !defined(RT_NO_VECTOR_CLONES)
#    define RT_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#    define RT_VECTOR_CLONES_ON
#  endif
#endif
#ifndef RT_VECTOR_CLONES
#  define RT_VECTOR_CLONES
#endif

/* For scalar routines built on exact products (fma): baseline x86-64 has no
 * FMA instruction, so there fma() is a call into libm (a jump through the
 * PLT and its own dispatch).  RT_FMA_CLONES also builds a copy of the
 * function with the instruction, picked at load time as above.  fma() is
 * exactly rounded either way, so the results are the same on every CPU. */
#if defined(RT_VECTOR_CLONES_ON)
#  define RT_FMA_CLONES __attribute__((target_clones("fma", "default")))
#else
#  define RT_FMA_CLONES
#endif

/* A hint to fetch the cache line at p now (no effect on results): where a
 * packet will soon read objects scattered over memory. */
#if defined(__GNUC__) && !defined(RT_NO_PREFETCH)
#  define RT_PREFETCH(p) __builtin_prefetch(p)
#else
#  define RT_PREFETCH(p) ((void)(p))
#endif

/* Before a short fixed-length loop over the lanes of one item (a 4-float
 * box row) inside a loop over items: gcc 12 unrolls such a loop completely
 * before it vectorizes, and then finds the resulting scalar selects
 * "unprofitable" to pack; kept as a loop it becomes one vector operation
 * (clang does either way).  Nothing on compilers without the pragma. */
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)
#  define RT_LANE_LOOP _Pragma("GCC unroll 1")
#else
#  define RT_LANE_LOOP
#endif

#endif
