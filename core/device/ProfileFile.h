#pragma once
/// \file ProfileFile.h
/// Device profiles as small, commented TOML documents (what `mpctuner calibrate` writes and
/// `--device` reads). Read as untrusted input: every field is checked, unknown keys refused, and
/// an error names the file, the line, the column and the field.

#include "solver/DeviceProfile.h"

#include <stdexcept>
#include <string>

namespace mpct {

/// "FILE:LINE:COL: field: message".
struct ProfileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The profile of `text` (`fileName` for messages). Throws ProfileError.
DeviceProfile readProfile(const std::string& text, const std::string& fileName);
DeviceProfile readProfileFile(const std::string& path);

/// The TOML document, with comments saying what each number is.
std::string profileToToml(const DeviceProfile& profile);
/// Written to a temporary file and renamed into place. Throws std::runtime_error.
void writeProfileFile(const std::string& path, const DeviceProfile& profile);

} // namespace mpct
