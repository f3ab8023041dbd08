#pragma once
/// \file PrintableOutput.h
/// What the command line prints reaches a terminal: a problem's name, a constraint's, a device
/// profile's, a stored path or a hostile TOML key in an error message could carry ESC, BEL, CR or
/// bidirectional controls that retitle the terminal, clear it, hide or reorder what follows. The
/// whole of standard output and standard error goes through printable() (core/base/Escape.h),
/// once, here: no print site has to remember it.

#include <iosfwd>
#include <memory>

namespace mpct::cli {

/// Filters `stream` through printable() while it lives (its previous buffer restored after).
class PrintableOutput {
public:
    explicit PrintableOutput(std::ostream& stream);
    ~PrintableOutput();
    PrintableOutput(const PrintableOutput&) = delete;
    PrintableOutput& operator=(const PrintableOutput&) = delete;

private:
    class Buffer;
    std::ostream& m_stream;
    std::streambuf* m_original;
    std::unique_ptr<Buffer> m_buffer;
};

} // namespace mpct::cli
