#pragma once
// The band-passed EMG signal as the spectral stage reads it (docs/architecture.md,
// "Spectral fatigue indices"): either its samples, or - after `sare emg summary`
// rectified them in place (FastEmgPipeline::processInPlace) - the rectified
// samples and one sign bit per sample. |y| with its sign restored is y exactly,
// so the spectrum of the view equals that of the band-passed samples bit for
// bit, at 1/64 of their memory instead of a second copy.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sare::emg {

// Which samples of a signal were negative, one bit each.
class SignBits {
public:
    // n samples, none negative.
    void reset(std::size_t n)
    {
        m_words.assign((n + 63) / 64, 0);
        m_size = n;
    }
    bool negative(std::size_t i) const { return (m_words[i >> 6] >> (i & 63)) & 1u; }
    std::uint64_t word(std::size_t w) const { return m_words[w]; } // samples 64 w .. 64 w + 63
    void setWord(std::size_t w, std::uint64_t bits) { m_words[w] = bits; }
    std::size_t size() const { return m_size; }

private:
    std::vector<std::uint64_t> m_words;
    std::size_t m_size = 0;
};

class BandpassedSignal {
public:
    BandpassedSignal() = default;
    explicit BandpassedSignal(std::span<const double> samples) : m_values(samples) {}
    // `signs` must outlive the view and cover the rectified samples.
    BandpassedSignal(std::span<const double> rectified, const SignBits &signs)
        : m_values(rectified), m_signs(&signs)
    {
    }

    std::size_t size() const { return m_values.size(); }
    bool empty() const { return m_values.empty(); }

    double operator[](std::size_t i) const
    {
        if (!m_signs)
            return m_values[i];
        return std::bit_cast<double>(std::bit_cast<std::uint64_t>(m_values[i]) ^
                                     (std::uint64_t(m_signs->negative(m_offset + i)) << 63));
    }

    // Samples [begin, begin + count) (clamped to the signal).
    BandpassedSignal part(std::size_t begin, std::size_t count) const
    {
        BandpassedSignal p = *this;
        begin = begin < size() ? begin : size();
        count = count < size() - begin ? count : size() - begin;
        p.m_values = m_values.subspan(begin, count);
        p.m_offset = m_offset + begin;
        return p;
    }

    // Index of the first NaN or infinite sample (a sign does not change that), or size().
    std::size_t firstNonFinite() const
    {
        for (std::size_t i = 0; i < m_values.size(); ++i)
            if (!std::isfinite(m_values[i]))
                return i;
        return m_values.size();
    }

    // Copies samples [begin, begin + out.size()) into out.
    void copyTo(std::size_t begin, std::span<double> out) const;

private:
    std::span<const double> m_values;
    const SignBits *m_signs = nullptr;
    std::size_t m_offset = 0; // of m_values[0] in the sign bits
};

} // namespace sare::emg
