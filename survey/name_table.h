// The names an enum has in files and reports, looked up both ways from one table.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace nf::survey {

template <class E>
struct NamedValue {
    E value;
    std::string_view name;
};

template <class E>
std::string_view nameIn(std::span<const NamedValue<E>> table, E value) {
    for (const NamedValue<E>& n : table)
        if (n.value == value) return n.name;
    return {};
}

template <class E>
std::optional<E> valueIn(std::span<const NamedValue<E>> table, std::string_view name) {
    for (const NamedValue<E>& n : table)
        if (n.name == name) return n.value;
    return std::nullopt;
}

}  // namespace nf::survey
