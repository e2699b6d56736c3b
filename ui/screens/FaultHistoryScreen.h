#pragma once
// Screen "faults": every fault, newest first, with when it happened, its code and sentence,
// the offending value and the limit it broke, and when and by whom it was acknowledged; the
// latched one can be acknowledged from here. With the studio database (a FaultHistoryRecorder)
// the list is the stored history of every suit session, kept across reconnects and restarts;
// without one, the faults of this session only.

#include <QDateTime>
#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace sare::runtime {
class FaultHistoryRecorder;
class SuitSession;
struct SessionFault;
} // namespace sare::runtime

namespace sare::ui {

class SuitConnection;

class FaultHistoryScreen : public QWidget {
    Q_OBJECT
public:
    // recorder may be null: nothing is kept beyond the session.
    explicit FaultHistoryScreen(SuitConnection &connection, runtime::FaultHistoryRecorder *recorder = nullptr,
                                QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }
    // The most rows shown from the stored history.
    static constexpr int kStoredRowsShown = 500;

public Q_SLOTS:
    void rebuild(); // a fault raised, a session opened or closed, the recorder's changes

private:
    struct Row {
        QDateTime at;
        double sessionTimeS = 0.0;
        QString code;
        QString sentence;
        double value = 0.0;
        double limit = 0.0;
        QString acknowledged; // empty: not stored
        QString session;      // empty: the current one, not stored
        bool current = true;  // raised by the session connected now
    };
    void attach(runtime::SuitSession *session);
    QList<Row> sessionRows() const;
    QList<Row> storedRows(QString *error) const;
    void fill(const QList<Row> &rows);
    void summarise(const QList<Row> &rows, const QString &storageError);

    SuitConnection &m_connection;
    runtime::FaultHistoryRecorder *m_recorder;
    QTableWidget *m_table = nullptr;
    QLabel *m_summary = nullptr;
    QPushButton *m_acknowledge = nullptr;
    QList<Row> m_rows;      // as last read, for the summary between faults
    QString m_storageError; // why the stored history could not be read or written, if so
};

} // namespace sare::ui
