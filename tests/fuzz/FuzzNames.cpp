// libFuzzer harness: hostile names (a problem's, a constraint's, a device profile's: any bytes,
// control and bidirectional characters among them) through the reader, every export of a setting
// and every text a person is shown. The generated C must be ASCII without control characters
// (no compiler refuses it, no reader sees it reordered); what a terminal or a label shows must
// hold no control character and no bidirectional control.
#include "base/Escape.h"
#include "device/ProfileFile.h"
#include "export/ControllerExport.h"
#include "export/Export.h"
#include "problem/ProblemReader.h"
#include "sim/ClosedLoop.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string shipped(const std::string& path)
{
    std::ifstream f(std::string(MPCT_SOURCE_DIR) + "/resources/" + path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// `text` with the value of its first line starting `key = ` replaced by `value`.
std::string withValue(std::string text, const std::string& key, const std::string& value)
{
    const size_t at = text.find("\n" + key + " = ") + 1;
    return text.replace(at, text.find('\n', at) - at, key + " = " + value);
}

void require(bool ok) // a broken property is a crash for the fuzzer to keep
{
    if (!ok)
        std::abort();
}

/// No byte beyond ASCII, no control character but a line break and a tab.
void asciiCode(const std::string& text)
{
    for (const char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        require(c < 0x80 && (c >= 0x20 || c == '\n' || c == '\t'));
    }
}

/// Nothing a terminal acts on and nothing that reorders text.
void printableText(const std::string& text)
{
    for (size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        require((c >= 0x20 && c != 0x7f) || c == '\n' || c == '\t');
        if (c >= 0x80) {
            const size_t n = mpct::utf8SequenceLength(std::string_view(text).substr(i));
            require(n > 0);
            require(!mpct::invisibleCodePoint(mpct::utf8CodePoint(std::string_view(text).substr(i), n)));
            i += n - 1;
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // Three names from the input, split at its first two NUL bytes.
    const std::string input(reinterpret_cast<const char*>(data), size);
    const size_t a = input.find('\0'), b = a == std::string::npos ? a : input.find('\0', a + 1);
    const std::string name = input.substr(0, a);
    const std::string constraint = a == std::string::npos ? "c" : input.substr(a + 1, b - a - 1);
    const std::string device = b == std::string::npos ? "" : input.substr(b + 1);
    static const std::string problemText = shipped("examples/pvtol.toml");
    static const std::string profileText = shipped("devices/pvtol.fast.device.toml");
    std::string doc = withValue(problemText, "name", mpct::tomlString(name));
    const size_t key = doc.find("thetadot_upper =");
    doc.replace(key, 14, mpct::tomlString(constraint));
    const mpct::ReadResult r = mpct::readProblem(doc, mpct::printable(name) + ".toml");
    for (const mpct::Diagnostic& e : r.errors)
        printableText(mpct::printable(e.str()));
    if (!r.problem)
        return 0;
    const mpct::Problem& p = *r.problem;

    // A device name reaches the exports only through a profile file, read as a user's would be.
    mpct::StudyOptions o = mpct::recommendedStudyOptions();
    mpct::DeviceProfile d;
    try {
        d = mpct::readProfile(withValue(profileText, "name", mpct::tomlString(device)), "fuzz.device.toml");
    } catch (const mpct::ProfileError& e) {
        printableText(mpct::printable(e.what()));
        d = mpct::readProfile(profileText, "fuzz.device.toml");
    }
    o.eval.devices = {d};
    mpct::Candidate c;
    c.pi = mpct::DesignVector::parse("kappa=2,mu_d=0.5,N_pred=5,n_ctr=3,rho_f=10,rho_cstr=1e6,max_iter=5");
    c.solver = mpct::SolverKind::Fast;
    c.status = mpct::Candidate::Status::Admissible;
    c.scenariosPassed = 10;
    c.batchesPassed = 1;
    const mpct::ExportContext x{p, "0123456789abcdef", 1, o, 300, 0.05, 100, "P.mpcproj"};
    try {
        const auto model = mpct::Model::compile(p, "fuzz.toml");
        for (const mpct::ExportedFile& f : mpct::exportController(x, c, model))
            if (f.name == "README.md") // UTF-8 allowed, but nothing that reorders or hides text
                printableText(f.text);
            else
                asciiCode(f.text);
        asciiCode(mpct::exportSettingHeader(x, c));
        (void)mpct::exportSettingJson(x, c);
        (void)mpct::exportAdmissibleCsv(x, {c});
    } catch (const mpct::CompileError&) {
    }
    // What the command line and the workbench print of it.
    printableText(mpct::printable(mpct::describeConditions(p, o.eval.sim) + " " + p.name + " " + d.summary()));
    for (const mpct::NamedExpr& k : p.constraints)
        printableText(mpct::printable(k.name));
    return 0;
}
