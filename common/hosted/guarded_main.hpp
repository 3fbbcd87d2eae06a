#pragma once
// Every program's main runs its body through guarded_main, so no exception reaches
// std::terminate (an abort, exit 134, with a C++ runtime message the user cannot act on):
//   InputError, FileError   exit 2: the input or an output path is wrong; "program: message"
//   anything else           exit 1: a true internal error, and the message says so
// Programs still catch what they can name better themselves; this is the floor under them.
#include <cstdio>
#include <exception>
#include <new>

#include "common/hosted/atomic_file.hpp"
#include "common/hosted/input_error.hpp"

namespace fopid::hosted {

template <class Body>
int guarded_main(const char* program, Body&& body) noexcept {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const FileError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: internal error: out of memory\n", program);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: an unknown exception\n", program);
    return 1;
  }
}

}  // namespace fopid::hosted
