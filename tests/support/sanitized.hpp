// IMPNAV_SANITIZED is 1 when this binary is built with a sanitizer that keeps a heap of its own
// (AddressSanitizer, ThreadSanitizer, MemorySanitizer), else 0. GCC says so with
// __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__; clang only through __has_feature.
#pragma once

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define IMPNAV_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define IMPNAV_SANITIZED 1
#endif
#endif
#ifndef IMPNAV_SANITIZED
#define IMPNAV_SANITIZED 0
#endif
