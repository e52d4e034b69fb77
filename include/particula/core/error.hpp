#pragma once
// Typed errors.  Always-on checks throw one of these with a message a user can act on;
// PARTICULA_ASSERT is the debug-only check for inner-loop invariants.
#include <cassert>
#include <stdexcept>
#include <string>

namespace particula {

/// Base of every error particula reports to a user.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Bad input: a case file, a command-line argument, an expression.  The CLI exits with 2.
class InputError : public Error {
public:
    using Error::Error;
};

/// Reading or writing a file failed.
class IoError : public Error {
public:
    using Error::Error;
};

/// A run went wrong (non-finite values, a state the method cannot handle).
class RunError : public Error {
public:
    using Error::Error;
};

} // namespace particula

#ifdef NDEBUG
#define PARTICULA_ASSERT(cond) ((void)0)
#else
#define PARTICULA_ASSERT(cond) assert(cond)
#endif
