#pragma once
// An enum's names in the order of its values: one table gives to_string, parse and the list a
// message or a --help offers.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/violations.hpp"

namespace gpmppi::config {

template <class E>
class EnumNames {
 public:
  /// what: the value's name in messages ("controller"); names: one per value, from 0.
  EnumNames(std::string what, std::vector<std::string> names)
      : what_(std::move(what)), names_(std::move(names)) {}
  const std::string& operator()(E value) const {
    return names_.at(static_cast<std::size_t>(value));
  }
  /// Throws std::invalid_argument "<what> (<name>) must be a, b or c".
  E parse(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) return static_cast<E>(i);
    }
    throw std::invalid_argument(what_ + " (" + name + ") must be " + one_of(names_));
  }
  const std::vector<std::string>& all() const { return names_; }

 private:
  std::string what_;
  std::vector<std::string> names_;
};

}  // namespace gpmppi::config
