#pragma once
/// \file StoreError.h
/// Why a project file was refused or could not be written: the message names the file first,
/// then, for damaged content, the table and the row.

#include <stdexcept>

namespace mpct {

struct StoreError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace mpct
