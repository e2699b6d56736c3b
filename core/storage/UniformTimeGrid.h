#pragma once
// Whether a CSV's time column lies on one uniform grid, checked as the rows
// stream past instead of keeping the column (18 million times, 144 MB, for a
// 30-minute 10 kHz file). The rules: with step s = (last - first) / (n - 1),
// every step between consecutive rows lies within s/2 of s, and every time
// t_i within s/2 of first + i s. Steps are checked through their smallest and
// largest. For times, |t_i - first - i s| <= s/2 is, for i >= 1,
//   (t_i - first) / (i + 1/2)  <=  s  <=  (t_i - first) / (i - 1/2),
// so all rows hold iff s lies between the largest left side and the smallest
// right side: two numbers kept per row, whatever s turns out to be.

#include <cstddef>
#include <optional>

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
    // glitch is named where it happens), else the time farthest off the grid
    // (relative to its row). Needs count() >= 2 and stepS() > 0.
    std::optional<Violation> violation() const;

private:
    struct Extreme {
        double value = 0.0;
        Violation row{};
    };

    std::size_t m_count = 0;
    double m_first = 0.0;
    double m_last = 0.0;
    Extreme m_smallestStep, m_largestStep;
    Extreme m_lowestStepBound;  // max over rows of (t_i - first) / (i + 1/2)
    Extreme m_highestStepBound; // min over rows of (t_i - first) / (i - 1/2)
};

} // namespace sare::storage
