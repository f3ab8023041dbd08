#include "PrintableOutput.h"

#include "base/Escape.h"

#include <ostream>
#include <streambuf>
#include <string>

namespace mpct::cli {

/// Passes text on through printable(), keeping an incomplete UTF-8 sequence at the end of a
/// write for the next one (a character may come in two writes).
class PrintableOutput::Buffer : public std::streambuf {
public:
    explicit Buffer(std::streambuf* to) : m_to(to) {}
    ~Buffer() override { drain(true); }

protected:
    int_type overflow(int_type c) override
    {
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            m_pending.push_back(traits_type::to_char_type(c));
            drain(false);
        }
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override
    {
        m_pending.append(s, static_cast<size_t>(n));
        drain(false);
        return n;
    }
    int sync() override { return m_to->pubsync(); }

private:
    /// Bytes at the end of m_pending that start a UTF-8 sequence not complete yet.
    size_t incompleteTail() const
    {
        const size_t n = m_pending.size();
        for (size_t back = 1; back <= 3 && back <= n; ++back) {
            const unsigned char c = static_cast<unsigned char>(m_pending[n - back]);
            if ((c & 0xC0u) == 0x80u)
                continue; // a continuation byte: look further back for its lead
            const size_t need = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
            return need > back ? back : 0;
        }
        return 0;
    }
    void drain(bool all)
    {
        const size_t keep = all ? 0 : incompleteTail();
        const std::string out = printable(std::string_view(m_pending).substr(0, m_pending.size() - keep));
        m_to->sputn(out.data(), static_cast<std::streamsize>(out.size()));
        m_pending.erase(0, m_pending.size() - keep);
    }

    std::streambuf* m_to;
    std::string m_pending;
};

PrintableOutput::PrintableOutput(std::ostream& stream)
    : m_stream(stream), m_original(stream.rdbuf()), m_buffer(std::make_unique<Buffer>(m_original))
{
    m_stream.rdbuf(m_buffer.get());
}

PrintableOutput::~PrintableOutput()
{
    m_stream.flush();
    m_stream.rdbuf(m_original);
    m_buffer.reset(); // its last bytes, into the stream's own buffer
    m_stream.flush();
}

} // namespace mpct::cli
