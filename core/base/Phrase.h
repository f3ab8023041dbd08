#pragma once
/// \file Phrase.h
/// A sentence told with its values apart, so that each client renders it in its language: the
/// command line and the files in English (render), the workbench through its translations
/// (widgets/Shown.h). `text` is English with %1 ... %9 where the arguments go; an argument is a
/// number, a name or text from the document (shown as written), another phrase, or a list of
/// phrases. Templates are marked MPCT_PHRASE("Phrase", "...") where they are written, which the
/// workbench's lupdate reads as QT_TRANSLATE_NOOP.

#include <string>
#include <vector>

/// Marks a phrase's English template for translation (context "Phrase").
#define MPCT_PHRASE(context, text) text

namespace mpct {

struct Phrase {
    struct Arg;
    enum class Joint { Comma, And }; ///< how a list's items are joined: "a, b, c" or "a, b and c"

    Phrase() = default;
    explicit Phrase(std::string english);
    /// A number with `digits` significant digits.
    Phrase& number(double v, int digits = 4);
    Phrase& integer(long long v);
    /// A name or a text from the document, not translated.
    Phrase& name(std::string v);
    Phrase& phrase(Phrase p);
    Phrase& list(std::vector<Phrase> items, Joint joint);

    std::string text;
    std::vector<Arg> args;
};

struct Phrase::Arg {
    enum class Kind { Number, Integer, Name, Phrase, List };
    Kind kind = Kind::Name;
    double number = 0.0;
    int digits = 4;
    long long integer = 0;
    std::string name;
    std::vector<Phrase> phrases; ///< Phrase: one; List: the items
    Joint joint = Joint::Comma;
};

// Defined where Arg is complete: a constructor written inside the class would instantiate
// std::vector<Arg>'s destructor while Arg is still only declared, which clang refuses.
inline Phrase::Phrase(std::string english) : text(std::move(english)) {}

/// The phrase in English, each number with its significant digits as the C locale prints it.
std::string render(const Phrase& phrase);
/// `v` with `digits` significant digits (the %g of the C locale): how every message prints a value.
std::string shortNumber(double v, int digits = 4);

} // namespace mpct
