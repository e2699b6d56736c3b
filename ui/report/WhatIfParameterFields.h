#pragma once
// The Reports screen's what-if editor: the four assist parameters an analyst varies
// (activation pressure and hysteresis, release and re-pressurise speed) over the recorded set.
// Each edit is checked as typed with the controller's metadata (ControllerParameters: range, then
// the cross-checks of the whole set); a refused value is said in words, naming the field, and the
// edited set is not offered until it passes.

#include "core/control/ControllerParameters.h"

#include <QWidget>

class QLabel;
class QLineEdit;

namespace sare::ui {

class WhatIfParameterFields : public QWidget {
    Q_OBJECT
public:
    explicit WhatIfParameterFields(QWidget *parent = nullptr);

    static const QStringList &keys();
    // The recorded set: every field shows its value and the edited set starts equal to it.
    // subject: the recording's upright baseline, for the cross-checks.
    void setRecorded(const control::ParameterValues &recorded, const control::SubjectContext &subject = {});
    const control::ParameterValues &recorded() const { return m_recorded; }
    // The recorded set with the fields' values; valid only when error() is empty.
    const control::ParameterValues &edited() const { return m_edited; }
    QString error() const;
    QLineEdit *field(const QString &key) const;

Q_SIGNALS:
    void editedChanged(const control::ParameterValues &edited); // only a set that passed

private:
    void check();

    control::ControllerParameters m_metadata;
    control::ParameterValues m_recorded, m_edited;
    control::SubjectContext m_subject;
    QList<QLineEdit *> m_fields; // in keys() order
    QLabel *m_error;
};

} // namespace sare::ui
