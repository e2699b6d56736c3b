#pragma once
// Whether a CSV's time column lies on one uniform grid, checked as the rows
// stream past instead of keeping the column (18 million times, 144 MB, for a
// 30-minute 10 kHz file). The rules: with step = (last - first) / (n - 1),
// every step between consecutive rows lies within half a step of it, and
// every time within half a step of first + i x step. Steps are checked through
// their smallest and largest; times through the two convex hulls of their
// residuals from the grid of the first step: a time's distance from any
// straight grid is largest on one of those hulls, which hold a few points
// for a real clock (at most every row, as the stored column did).

#include <cstddef>
#include <optional>
#include <vector>

namespace sare::storage {

class UniformTimeGrid {
public:
    void add(double timeS);

    std::size_t count() const { return m_count; }
    double first() const { return m_first; }
    double last() const { return m_last; }
    // (last - first) / (count - 1); needs count() >= 2.
    double stepS() const;

    struct Violation {
        std::size_t row;  // 0-based data row
        double timeS;     // its time
        double previousS; // the time of the row before it
    };
    // A row that breaks a rule, nullopt when the times are uniform: the
    // earlier of the smallest and largest step if either is off (a gap or a
    // glitch is named where it happens), else the time farthest off the grid. Needs count() >= 2 and stepS()
    // > 0.
    std::optional<Violation> violation() const;

private:
    struct Point {
        double x;        // row
        double residual; // time - first - row x the first step
        Violation row;
    };
    struct Step {
        double step = 0.0;
        Violation row{};
    };
    static void extend(std::vector<Point> &hull, const Point &p, double side);

    std::size_t m_count = 0;
    double m_first = 0.0;
    double m_last = 0.0;
    double m_referenceStep = 0.0;
    Step m_smallest, m_largest;
    std::vector<Point> m_upper, m_lower;
};

} // namespace sare::storage
