#pragma once
// Under the Reports screen's stored-session picker, beside Attach EMG…: a stored run's lift, a
// reason and "Exclude lift". A finished trial is read-only on the Trials screen; this is where a
// lift is excluded afterwards, stored with who, why and when (trialdb::excludeStoredLift), after
// which the screen builds the session's result again.

#include <QWidget>

class QComboBox;
class QLineEdit;
class QPushButton;

namespace sare::storage {
class StudioDatabase;
}

namespace sare::ui {

class StoredLiftExclusionPanel : public QWidget {
    Q_OBJECT
public:
    StoredLiftExclusionPanel(storage::StudioDatabase &database, QString operatorName,
                             QWidget *parent = nullptr);

    void setSession(qint64 sessionId); // 0: none
    int liftCount() const;
    // Chooses lift `lift` of scenario run `runId`; false when the session has no such lift.
    bool setCurrentLift(qint64 runId, int lift);
    void setReason(const QString &reason);
    // Stores the exclusion of the chosen lift; false with *error (also shown) when refused.
    bool excludeCurrentLift(QString *error = nullptr);

Q_SIGNALS:
    void excluded(qint64 sessionId, qint64 runId, int lift);
    void failed(const QString &error);

private:
    void reload();

    storage::StudioDatabase &m_database;
    QString m_operator;
    qint64 m_session = 0;
    QComboBox *m_lifts = nullptr;
    QLineEdit *m_reason = nullptr;
    QPushButton *m_exclude = nullptr;
};

} // namespace sare::ui
