// ccm/detail/fp_contract_off.hpp — no fused multiply-add in ccm's own code, whatever the flags.
//
// Every .cpp file of ccm includes this header FIRST (before any other #include; a ctest check,
// tests/check_fp_contract_first.cmake, enforces it), and no public header includes it: it is
// not an interface, only a switch for ccm's translation units. It lives in src/ccm/detail/
// because it is the one private header every folder of src/ needs, and is not installed.
//
// Why: a compiler may contract a*b + c into one fused multiply-add (FMA) instruction, which rounds
// once instead of twice. g++ does so by default for C++ on every target with FMA (aarch64, x86-64
// with -mfma or -march=native); clang does so within an expression by default. The results are
// then no longer the same on a machine with FMA and one without, at -O0 and -O2, or between two
// compilers, and the meshes (constructions such as circumcentres and intersection points included)
// would differ from one platform to the next. With this header the plain one-line build
// `c++ -std=c++17 -O2 -Isrc -Ithird_party src/*/*.cpp` gives the same bytes everywhere without any
// flag (docs/determinism.md).
//
// - g++: `#pragma GCC optimize("fp-contract=off")` applies to every function defined after it in
//   the translation unit, overriding -ffp-contract=fast/on from the command line. Placed before any
//   other #include, it covers the std:: templates instantiated here too, so every function of the
//   translation unit has the same options and inlining is essentially unaffected (measured:
//   the same instruction count for `ccm run`, docs/determinism.md).
// - clang: `#pragma STDC FP_CONTRACT OFF` at file scope holds until the end of the translation
//   unit. clang honours it under its default (-ffp-contract=on) and -ffp-contract=off, but NOT
//   under -ffp-contract=fast, which contracts across statements ignoring every pragma. The exact
//   predicates are written to stay exact even then (predicates/predicates.cpp); bit-identical
//   constructions under clang -ffp-contract=fast are not promised (docs/determinism.md).
//
// The CMake build also passes -ffp-contract=off; correctness does not need it.
//
// SPDX-License-Identifier: MIT
#pragma once

// Doubles must be evaluated in double precision: with x87 extended precision (32-bit x86 without
// SSE2 math) the error-free transformations of the predicates are not error-free.
#if defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ != 0
#error "ccm needs double arithmetic in double precision (FLT_EVAL_METHOD 0): use SSE2 math (-mfpmath=sse)"
#endif

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#elif defined(_MSC_VER)
#pragma fp_contract(off)
#endif
