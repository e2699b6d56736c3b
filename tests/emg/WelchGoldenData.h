#pragma once
// Reader for the SciPy Welch golden cases in tests/data/emg/welch_cases.txt
// (made by make_welch_golden.py; the format is described there).

#include "core/emg/SpectralFatigue.h"
#include "tests/emg/GoldenData.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sare::emg::golden {

struct WelchCase {
    QString name;
    double fs = 0.0;
    SpectralFatigueSettings settings;
    std::size_t nperseg = 0;
    std::size_t noverlap = 0;
    std::vector<double> samples;
    std::size_t segments = 0;
    double mdf = 0.0;
    double mnf = 0.0;
    double bandPower = 0.0;
    std::size_t bandBins = 0;
    std::vector<double> psd;
};

// x[i] = offset + sum a sin(2 pi f i / fs + phi), in the order numpy evaluates it.
inline std::vector<double> sinesFormula(std::size_t n, double fs, double offset, const QString &sines)
{
    std::vector<double> x(n, offset);
    for (const QString &s : sines.split(QLatin1Char(','))) {
        const QStringList p = s.split(QLatin1Char(':'));
        const double a = toDouble(p[0]), f = toDouble(p[1]), phi = toDouble(p[2]);
        for (std::size_t i = 0; i < n; ++i)
            x[i] = x[i] + a * std::sin(2.0 * std::numbers::pi * f * double(i) / fs + phi);
    }
    return x;
}

inline std::vector<WelchCase> readWelchCases()
{
    const QStringList lines = readLines(QStringLiteral("welch_cases.txt"));
    std::vector<WelchCase> cases;
    qsizetype i = 0;
    const auto readValues = [&](std::size_t n) {
        std::vector<double> v;
        v.reserve(n);
        for (std::size_t k = 0; k < n; ++k)
            v.push_back(toDouble(lines.at(i++)));
        return v;
    };
    while (i < lines.size()) {
        const QStringList w = lines.at(i++).split(QLatin1Char(' '));
        const QString key = w.first();
        if (key == QLatin1String("case")) {
            cases.emplace_back();
            cases.back().name = w.at(1);
            continue;
        }
        if (cases.empty())
            throw std::runtime_error("welch_cases.txt: data before the first case");
        WelchCase &c = cases.back();
        if (key == QLatin1String("fs"))
            c.fs = toDouble(w.at(1));
        else if (key == QLatin1String("window_s"))
            c.settings.windowS = toDouble(w.at(1));
        else if (key == QLatin1String("overlap"))
            c.settings.overlapFraction = toDouble(w.at(1));
        else if (key == QLatin1String("nperseg"))
            c.nperseg = w.at(1).toULongLong();
        else if (key == QLatin1String("noverlap"))
            c.noverlap = w.at(1).toULongLong();
        else if (key == QLatin1String("band")) {
            c.settings.bandLowHz = toDouble(w.at(1));
            c.settings.bandHighHz = toDouble(w.at(2));
        } else if (key == QLatin1String("samples"))
            c.samples = readValues(w.at(1).toULongLong());
        else if (key == QLatin1String("formula"))
            c.samples = sinesFormula(w.at(1).toULongLong(), c.fs, toDouble(w.at(2)), w.at(3));
        else if (key == QLatin1String("segments"))
            c.segments = w.at(1).toULongLong();
        else if (key == QLatin1String("mdf"))
            c.mdf = toDouble(w.at(1));
        else if (key == QLatin1String("mnf"))
            c.mnf = toDouble(w.at(1));
        else if (key == QLatin1String("band_power"))
            c.bandPower = toDouble(w.at(1));
        else if (key == QLatin1String("band_bins"))
            c.bandBins = w.at(1).toULongLong();
        else if (key == QLatin1String("psd"))
            c.psd = readValues(w.at(1).toULongLong());
        else if (key != QLatin1String("end"))
            throw std::runtime_error("welch_cases.txt: unknown line " + key.toStdString());
    }
    return cases;
}

inline double relativeError(double value, double reference)
{
    return std::fabs(value - reference) / std::fabs(reference);
}

} // namespace sare::emg::golden
