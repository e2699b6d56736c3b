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
    void rebuild(); // faultRaised, state changes and the recorder's changes call it

private:
    struct Row;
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
};

} // namespace sare::ui
