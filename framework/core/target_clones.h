#pragma once
// An AVX2 clone beside the default code, picked at load time by the processor (GCC's
// target_clones). Clang accepts the attribute only on a function's first declaration, which for
// these member functions is in their headers; its builds (the fuzz preset) go without it.
#if defined(__clang__)
#define BBOE_AVX2_CLONES
#else
#define BBOE_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif
