#include "sim/Conditions.h"

#include "sim/ClosedLoop.h"

namespace mpct {

namespace {

/// "name text": a component and the distribution or value written for it.
Phrase named(const std::string& name, const std::string& text)
{
    return Phrase(MPCT_PHRASE("Phrase", "%1 %2")).name(name).name(text);
}

} // namespace

Phrase settlePhrase(const Problem& problem, double window)
{
    const SettleSpec& s = problem.settle;
    const Phrase dwell =
        s.dwell || window > 0
            ? Phrase(MPCT_PHRASE("Phrase", "%1%2")).number(s.dwell.value_or(window)).name(problem.unitSuffix())
            : Phrase(MPCT_PHRASE("Phrase", "the study's window T"));
    if (s.tolerances.empty())
        return Phrase(MPCT_PHRASE("Phrase", "at rest (every state moving by at most %1 of its range) for %2"))
            .number(s.rest)
            .phrase(dwell);
    std::vector<Phrase> names, tols;
    for (const SettleSpec::Tolerance& t : s.tolerances) {
        names.push_back(Phrase("%1").name(t.state));
        tols.push_back(Phrase("%1").number(t.value));
    }
    return Phrase(s.tolerances.size() == 1 ? MPCT_PHRASE("Phrase", "%1 within %2 of its set-point for %3")
                                           : MPCT_PHRASE("Phrase", "%1 within %2 of their set-points for %3"))
        .list(names, Phrase::Joint::And)
        .list(tols, Phrase::Joint::And)
        .phrase(dwell);
}

std::string describeSettle(const Problem& problem, double window) { return render(settlePhrase(problem, window)); }

namespace {

/// The disturbances' signals, each as the document writes it.
std::vector<Phrase> disturbanceSignals(const Problem& problem)
{
    std::vector<Phrase> d;
    for (size_t j = 0; j < problem.d.size(); ++j) {
        const Disturbance& v = problem.disturbances[j];
        switch (v.kind) {
        case Disturbance::Kind::Constant:
            d.push_back(Phrase(MPCT_PHRASE("Phrase", "%1: %2")).name(problem.d[j]).name(v.value.text));
            break;
        case Disturbance::Kind::Step:
            d.push_back(Phrase(MPCT_PHRASE("Phrase", "%1: a step of %2 at %3%4"))
                            .name(problem.d[j])
                            .name(v.value.text)
                            .name(v.at.text)
                            .name(problem.unitSuffix()));
            break;
        case Disturbance::Kind::Piecewise:
            d.push_back(Phrase(MPCT_PHRASE("Phrase", "%1: %2 every %3%4"))
                            .name(problem.d[j])
                            .name(v.value.text)
                            .name(v.period.text)
                            .name(problem.unitSuffix()));
            break;
        }
    }
    return d;
}

} // namespace

Phrase deploymentPhrase(const Problem& problem, const SimOptions& o)
{
    Phrase s;
    switch (o.delay) {
    case Delay::None:
        s = Phrase(MPCT_PHRASE(
            "Phrase", "each solve's control applied at the instant it was computed for (no computation delay)"));
        break;
    case Delay::Update:
        s = Phrase(MPCT_PHRASE("Phrase", "each solve's control applied at the next updating instant, the controller "
                                         "optimising from the state it predicts there"));
        break;
    case Delay::UpdateUncompensated:
        s = Phrase(MPCT_PHRASE("Phrase", "each solve's control applied at the next updating instant, optimised from "
                                         "the state measured one updating period before"));
        break;
    }
    const Phrase exact = Phrase(MPCT_PHRASE("Phrase", "%1, the state measured exactly")).phrase(s);
    if (!o.scenarioSignals || !problem.hasSignals())
        return exact;
    std::vector<Phrase> noise;
    for (size_t i = 0; i < problem.noise.size(); ++i)
        if (!(problem.noise[i].kind == Distribution::Kind::Constant && problem.noise[i].a == 0.0))
            noise.push_back(named(problem.x[i], problem.noise[i].text));
    s = noise.empty() ? exact
                      : Phrase(MPCT_PHRASE("Phrase", "%1, the state measured with noise (%2)"))
                            .phrase(s)
                            .list(noise, Phrase::Joint::Comma);
    if (!problem.d.empty())
        s = Phrase(MPCT_PHRASE("Phrase",
                               "%1, disturbances the controller does not know (%2; it predicts with their nominal "
                               "values)"))
                .phrase(s)
                .list(disturbanceSignals(problem), Phrase::Joint::Comma);
    if (problem.steps.count > 0) {
        std::vector<Phrase> q;
        for (size_t i = 0; i < problem.steps.q.size(); ++i)
            if (problem.steps.q[i])
                q.push_back(named(problem.q[i], problem.steps.q[i]->text));
        s = Phrase(problem.steps.count == 1
                       ? MPCT_PHRASE("Phrase", "%1, %2 set-point step (%3, each %4%5 after the one before), the loop "
                                               "settling again after each")
                       : MPCT_PHRASE("Phrase", "%1, %2 set-point steps (%3, each %4%5 after the one before), the loop "
                                               "settling again after each"))
                .phrase(s)
                .integer(problem.steps.count)
                .list(q, Phrase::Joint::Comma)
                .name(problem.steps.at.text)
                .name(problem.unitSuffix());
    }
    return s;
}

std::string describeDeployment(const Problem& problem, const SimOptions& o)
{
    return render(deploymentPhrase(problem, o));
}

Phrase conditionsPhrase(const Problem& problem, const SimOptions& o)
{
    const Phrase rest = Phrase(MPCT_PHRASE("Phrase", "every solve within dev_acc tau_u (dev_acc = %1), every "
                                                     "constraint violation at most c_max = %2, %3"))
                            .number(o.devAcc)
                            .number(o.cMax)
                            .phrase(deploymentPhrase(problem, o));
    const std::string unit = problem.unitSuffix();
    if (o.horizon == Horizon::Window)
        return Phrase(MPCT_PHRASE("Phrase", "over the paper's window T = %1%2: J_ol(m) <= gamma J_ol(1) with gamma = "
                                            "%3, %4"))
            .number(o.T)
            .name(unit)
            .number(o.gamma)
            .phrase(rest);
    if (o.scenarioSignals && problem.hasSignals())
        return Phrase(MPCT_PHRASE("Phrase", "each closed loop settled by T_max = %1%2 after the start and after every "
                                            "step (%3) and stayed so until the next, its open-loop cost contracting "
                                            "by gamma = %4 over the first %5%2 window after the start and after each "
                                            "set-point step, %6"))
            .number(problem.settleTMax())
            .name(unit)
            .phrase(settlePhrase(problem, o.T))
            .number(o.gamma)
            .number(o.T)
            .phrase(rest);
    return Phrase(MPCT_PHRASE("Phrase", "each closed loop settled by T_max = %1%2 (%3), its open-loop cost "
                                        "contracting by gamma = %4 over every %5%2 window until then, %6"))
        .number(problem.settleTMax())
        .name(unit)
        .phrase(settlePhrase(problem, o.T))
        .number(o.gamma)
        .number(o.T)
        .phrase(rest);
}

std::string describeConditions(const Problem& problem, const SimOptions& o)
{
    return render(conditionsPhrase(problem, o));
}

} // namespace mpct
