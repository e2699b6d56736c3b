#include "ui/report/WhatIfParameterFields.h"

#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>

namespace sare::ui {

WhatIfParameterFields::WhatIfParameterFields(QWidget *parent)
    : QWidget(parent), m_metadata(control::ControllerParameters::loadBuiltIn()), m_error(new QLabel(this))
{
    setObjectName(QStringLiteral("whatIfParameterFields"));
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    int column = 0;
    for (const QString &key : keys()) {
        const control::ParameterInfo *info = m_metadata.find(key);
        auto *edit = new QLineEdit(this);
        edit->setObjectName(QStringLiteral("whatIf_") + key);
        edit->setToolTip(info->description);
        edit->setMaximumWidth(90);
        auto *label = new QLabel(tr("%1 (%2)").arg(info->name, info->unit), this);
        label->setBuddy(edit);
        grid->addWidget(label, 0, column);
        grid->addWidget(edit, 1, column);
        ++column;
        m_fields << edit;
        connect(edit, &QLineEdit::textEdited, this, &WhatIfParameterFields::check);
    }
    auto *reset = new QPushButton(tr("Recorded values"), this);
    reset->setObjectName(QStringLiteral("whatIfResetButton"));
    reset->setToolTip(tr("Put the recorded values back in the four fields"));
    connect(reset, &QPushButton::clicked, this, [this] { setRecorded(m_recorded, m_subject); });
    grid->addWidget(reset, 1, column);
    grid->setColumnStretch(column + 1, 1);
    m_error->setObjectName(QStringLiteral("whatIfParameterError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c62828;"));
    grid->addWidget(m_error, 2, 0, 1, column + 2);
}

const QStringList &WhatIfParameterFields::keys()
{
    static const QStringList k{
        QStringLiteral("activation_pressure_kpa"), QStringLiteral("activation_hysteresis_kpa"),
        QStringLiteral("release_speed_mm_per_s"), QStringLiteral("repressurise_speed_mm_per_s")};
    return k;
}

void WhatIfParameterFields::setRecorded(const control::ParameterValues &recorded,
                                        const control::SubjectContext &subject)
{
    m_recorded = recorded;
    m_subject = subject;
    for (int i = 0; i < m_fields.size(); ++i)
        m_fields[i]->setText(control::formatNumber(recorded.value(keys()[i])));
    check();
}

QLineEdit *WhatIfParameterFields::field(const QString &key) const
{
    const qsizetype i = keys().indexOf(key);
    return i < 0 ? nullptr : m_fields[i];
}

QString WhatIfParameterFields::error() const
{
    return m_error->text();
}

void WhatIfParameterFields::check()
{
    control::ParameterValues edited = m_recorded;
    QStringList problems;
    for (int i = 0; i < m_fields.size(); ++i) {
        const QString &key = keys()[i];
        const QString name = m_metadata.find(key)->name;
        const QString text = m_fields[i]->text().trimmed();
        bool ok = false;
        double v = QLocale().toDouble(text, &ok);
        if (!ok)
            v = QLocale::c().toDouble(text, &ok);
        if (!ok) {
            problems << (text.isEmpty() ? tr("%1: enter a value").arg(name)
                                        : tr("%1: '%2' is not a number").arg(name, text));
            continue;
        }
        if (const auto refused = m_metadata.validateValue(key, v)) {
            problems << QString(*refused).replace(key, name);
            continue;
        }
        edited[key] = v;
    }
    if (problems.isEmpty())
        for (QString p : m_metadata.crossCheck(edited, m_subject))
            problems << p;
    for (QString &p : problems)
        for (const QString &key : keys())
            p.replace(key, m_metadata.find(key)->name);
    m_error->setText(problems.isEmpty() ? QString()
                                        : tr("Not previewed: %1").arg(problems.join(QStringLiteral("; "))));
    if (!problems.isEmpty())
        return;
    m_edited = edited;
    Q_EMIT editedChanged(m_edited);
}

} // namespace sare::ui
