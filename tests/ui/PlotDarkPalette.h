#pragma once
// A dark palette for the plot tests, and how much of a widget's grab is one
// colour: a plot drawn in its widget's palette has a canvas mostly of Base.

#include <QColor>
#include <QImage>
#include <QPalette>
#include <QWidget>

namespace sare::test {

inline QPalette darkPlotPalette()
{
    QPalette p;
    p.setColor(QPalette::Window, QColor(40, 40, 44));
    p.setColor(QPalette::WindowText, QColor(230, 230, 230));
    p.setColor(QPalette::Base, QColor(30, 30, 34));
    p.setColor(QPalette::Text, QColor(235, 235, 235));
    p.setColor(QPalette::Mid, QColor(90, 90, 96));
    p.setColor(QPalette::PlaceholderText, QColor(150, 150, 160));
    p.setColor(QPalette::ToolTipBase, QColor(60, 60, 40));
    p.setColor(QPalette::ToolTipText, QColor(240, 240, 220));
    return p;
}

// The share (0..1) of `widget`'s pixels, on a 3-pixel lattice inside it, that are `colour`.
inline double colourShare(QWidget *widget, const QColor &colour)
{
    const QImage image = widget->grab().toImage();
    int hits = 0, all = 0;
    for (int y = 2; y < image.height() - 2; y += 3)
        for (int x = 2; x < image.width() - 2; x += 3, ++all)
            hits += QColor(image.pixel(x, y)) == colour;
    return all ? double(hits) / all : 0.0;
}

} // namespace sare::test
