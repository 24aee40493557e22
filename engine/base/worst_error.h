#pragma once
// The one reduction over errors, used by every check that takes the largest
// of many: a NaN (a broken sample, an unwritten read-back) is worse than any
// number. std::max drops a NaN that comes second (max(0, NaN) is 0), so an
// all-NaN buffer would score 0 and pass `error < tolerance`; here it scores
// NaN, and every `error <= tolerance` reads false.
#include <cmath>
#include <initializer_list>
#include <limits>

namespace donut {

// Whether `candidate` is worse than `current`: larger, or a NaN where
// `current` is not one (the first NaN stays the worst).
inline bool isWorseError(double candidate, double current) {
    return std::isnan(candidate) ? !std::isnan(current) : candidate > current;
}

// The worse of two errors: NaN when either is.
inline double worseError(double a, double b) { return isWorseError(b, a) ? b : a; }

// The worst of several errors (0 for none): NaN when any is.
inline double worseErrors(std::initializer_list<double> errors) {
    double worst = 0.0;
    for (const double e : errors) worst = worseError(worst, e);
    return worst;
}

// The worst of errors added one at a time (0 when none was).
class WorstError {
public:
    void add(double error) { worst_ = worseError(worst_, error); }
    double value() const { return worst_; }

private:
    double worst_ = 0.0;
};

// The worst of error(item) over a range (0 for an empty range).
template <class Range, class ErrorOf>
double worstError(const Range& items, ErrorOf error) {
    WorstError worst;
    for (const auto& item : items) worst.add(double(error(item)));
    return worst.value();
}

}  // namespace donut
