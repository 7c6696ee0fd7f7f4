// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cassert>
#include <utility>
#include <variant>

namespace furrow {

/// A value or an error, in the spirit of C++23 std::expected (not available in g++ 12).
/// Callers must look at ok() before value(): value() on an error asserts.
template <typename T, typename E>
class Expected {
public:
    Expected(T value) : data_(std::in_place_index<0>, std::move(value)) {}
    Expected(E error) : data_(std::in_place_index<1>, std::move(error)) {}

    [[nodiscard]] bool ok() const { return data_.index() == 0; }
    explicit operator bool() const { return ok(); }

    const T &value() const & { assert(ok()); return std::get<0>(data_); }
    T &value() & { assert(ok()); return std::get<0>(data_); }
    T &&value() && { assert(ok()); return std::get<0>(std::move(data_)); }
    const T &operator*() const & { return value(); }
    const T *operator->() const { return &value(); }
    T *operator->() { return &value(); }

    const E &error() const { assert(!ok()); return std::get<1>(data_); }

private:
    std::variant<T, E> data_;
};

} // namespace furrow
