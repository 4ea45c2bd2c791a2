#pragma once
// Runs `f`, which must throw sph::InputError, and returns the error so a test
// can check its file, line and message.
#include "sph/dictionary/InputError.hpp"

#include <catch2/catch.hpp>

#include <functional>

namespace sph::testsupport {

inline InputError errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    return InputError("unreachable");
}

}  // namespace sph::testsupport
