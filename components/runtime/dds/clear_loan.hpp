#pragma once

#include <cstddef>

namespace gpmppi::runtime {

/// Zeroes a loaned sample before it is filled, without evicting the caches for large loans.
void clear_loan(void* memory, std::size_t bytes);

}  // namespace gpmppi::runtime
