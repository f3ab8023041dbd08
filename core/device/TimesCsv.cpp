#include "device/TimesCsv.h"

#include "base/Files.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace mpct {

namespace {

constexpr size_t kColumns = std::size(kTimesColumns);
constexpr size_t kMaxBytes = size_t{256} << 20; // 256 MiB: millions of solves

/// The fields of one line, with the column (1-based) each starts at.
std::vector<std::pair<std::string, int>> split(const std::string& line)
{
    std::vector<std::pair<std::string, int>> out;
    size_t start = 0;
    for (;;) {
        const size_t comma = line.find(',', start);
        std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        // Surrounding blanks are allowed, as spreadsheets write them.
        const size_t a = f.find_first_not_of(" \t");
        const size_t b = f.find_last_not_of(" \t");
        const int column = static_cast<int>(start + (a == std::string::npos ? 0 : a)) + 1;
        out.emplace_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1), column);
        if (comma == std::string::npos)
            return out;
        start = comma + 1;
    }
}

} // namespace

std::vector<TimedSolve> readTimesCsv(const std::string& text, const std::string& file)
{
    auto fail = [&](int line, int column, const std::string& msg) -> void {
        throw TimesCsvError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + msg);
    };
    if (text.size() > kMaxBytes)
        fail(1, 1, "larger than 256 MiB");
    std::istringstream is(text);
    std::string line;
    int lineNo = 0;
    std::vector<int> index(kColumns, -1); // field index of each column read
    size_t fieldsPerLine = 0;
    std::vector<TimedSolve> out;
    while (std::getline(is, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty() || line[0] == '#')
            continue;
        const auto fields = split(line);
        if (fieldsPerLine == 0) { // the header
            for (size_t f = 0; f < fields.size(); ++f)
                for (size_t c = 0; c < kColumns; ++c)
                    if (fields[f].first == kTimesColumns[c]) {
                        if (index[c] >= 0)
                            fail(lineNo, fields[f].second, std::string("column '") + kTimesColumns[c] + "' twice");
                        index[c] = static_cast<int>(f);
                    }
            for (size_t c = 0; c < kColumns; ++c)
                if (index[c] < 0 && c != kOptionalTimesColumn) {
                    std::string all;
                    for (size_t k = 0; k < kColumns; ++k)
                        if (k != kOptionalTimesColumn)
                            all += std::string(all.empty() ? "" : ", ") + kTimesColumns[k];
                    fail(lineNo, 1,
                         std::string("the header has no column '") + kTimesColumns[c] + "' (needed: " + all +
                             "; optional: " + kTimesColumns[kOptionalTimesColumn] + ")");
                }
            fieldsPerLine = fields.size();
            continue;
        }
        if (fields.size() != fieldsPerLine)
            fail(lineNo, fields.back().second,
                 std::to_string(fields.size()) + " fields, the header has " + std::to_string(fieldsPerLine));
        double v[kColumns];
        for (size_t c = 0; c < kColumns; ++c) {
            if (index[c] < 0) {
                v[c] = 0.0; // the optional column, absent
                continue;
            }
            const auto& [s, column] = fields[static_cast<size_t>(index[c])];
            const char* end = s.data() + s.size();
            const auto [ptr, ec] = std::from_chars(s.data(), end, v[c]);
            if (s.empty() || ec != std::errc() || ptr != end || !std::isfinite(v[c]))
                fail(lineNo, column,
                     std::string("column '") + kTimesColumns[c] + "': expected a number, got '" + s.substr(0, 40) +
                         "'");
            const bool seconds = c + 1 == kColumns;
            if (seconds ? !(v[c] >= 0 && v[c] < 1e3) : !(v[c] >= 0 && v[c] <= 2e9 && v[c] == std::floor(v[c])))
                fail(lineNo, column,
                     std::string("column '") + kTimesColumns[c] +
                         "': " + (seconds ? "expected a time in [0, 1000) s" : "expected a count >= 0") + ", got '" +
                         s.substr(0, 40) + "'");
        }
        TimedSolve t;
        t.loop = static_cast<int>(v[0]);
        t.work.iterations = static_cast<int>(v[1]);
        t.work.costEvaluations = static_cast<int>(v[2]);
        t.work.gradientEvaluations = static_cast<int>(v[3]);
        t.work.hessianEvaluations = static_cast<int>(v[4]);
        t.work.subSteps = static_cast<int>(v[5]);
        t.work.steps = static_cast<int>(v[6]);
        t.work.nz = static_cast<int>(v[7]);
        t.work.factorisations = static_cast<int>(v[8]);
        t.work.qpSteps = static_cast<int>(v[9]);
        t.seconds = v[10];
        out.push_back(t);
    }
    if (fieldsPerLine == 0)
        fail(std::max(lineNo, 1), 1, "no header line");
    if (out.empty())
        fail(lineNo, 1, "no solves after the header");
    return out;
}

std::vector<TimedSolve> readTimesCsvFile(const std::string& path)
{
    try {
        return readTimesCsv(readRegularFile(path, kMaxBytes, "a solve-time CSV is at most 256 MiB"), path);
    } catch (const FileError& e) {
        throw TimesCsvError(e.positioned());
    }
}

std::string timesToCsv(const std::vector<TimedSolve>& solves)
{
    std::ostringstream os;
    for (size_t c = 0; c < kColumns; ++c)
        os << (c ? "," : "") << kTimesColumns[c];
    os << "\n" << std::setprecision(9);
    for (const TimedSolve& t : solves)
        os << t.loop << "," << t.work.iterations << "," << t.work.costEvaluations << "," << t.work.gradientEvaluations
           << "," << t.work.hessianEvaluations << "," << t.work.subSteps << "," << t.work.steps << "," << t.work.nz
           << "," << t.work.factorisations << "," << t.work.qpSteps << "," << t.seconds << "\n";
    return os.str();
}

} // namespace mpct
