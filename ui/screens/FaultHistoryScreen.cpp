#include "ui/screens/FaultHistoryScreen.h"

#include "core/storage/FaultLog.h"
#include "core/storage/StudioDatabase.h"
#include "devices/runtime/FaultHistoryRecorder.h"
#include "devices/runtime/SuitSession.h"
#include "ui/SuitConnection.h"
#include "ui/SuitStateText.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sare::ui {

namespace {
enum Column { Time, SessionTime, Code, Sentence, Value, Limit, Acknowledged, Session, ColumnCount };

bool hasLimit(control::FaultCode code)
{
    return code != control::FaultCode::EStop && code != control::FaultCode::SensorNodeFault &&
           code != control::FaultCode::ActuatorFault;
}

control::FaultCode codeNamed(const QString &name)
{
    for (int c = 1; c < control::kFaultCodeCount; ++c)
        if (name == QLatin1String(control::toString(control::FaultCode(c))))
            return control::FaultCode(c);
    return control::FaultCode::None;
}

QString clock(const QDateTime &t)
{
    return QLocale().toString(t.toLocalTime(), QStringLiteral("yyyy-MM-dd HH:mm:ss.zzz"));
}
} // namespace

FaultHistoryScreen::FaultHistoryScreen(SuitConnection &connection, runtime::FaultHistoryRecorder *recorder,
                                       QWidget *parent)
    : QWidget(parent), m_connection(connection), m_recorder(recorder)
{
    setObjectName(QStringLiteral("faultHistoryScreen"));
    auto *layout = new QVBoxLayout(this);
    auto *top = new QHBoxLayout;
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("faultSummary"));
    m_summary->setWordWrap(true);
    m_acknowledge = new QPushButton(tr("Acknowledge the latched fault"), this);
    m_acknowledge->setObjectName(QStringLiteral("faultsAcknowledgeButton"));
    top->addWidget(m_summary, 1);
    top->addWidget(m_acknowledge);
    layout->addLayout(top);

    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setObjectName(QStringLiteral("faultTable"));
    m_table->setHorizontalHeaderLabels({tr("Time"), tr("Session time"), tr("Fault"), tr("What happened"),
                                        tr("Value"), tr("Limit"), tr("Acknowledged"), tr("Suit session")});
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setWordWrap(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(Sentence, QHeaderView::Stretch);
    m_table->setColumnHidden(Acknowledged, !m_recorder);
    m_table->setColumnHidden(Session, !m_recorder);
    layout->addWidget(m_table, 1);

    connect(m_acknowledge, &QPushButton::clicked, this, [this] {
        if (runtime::SuitSession *s = m_connection.session())
            s->acknowledge();
    });
    connect(&m_connection, &SuitConnection::sessionOpened, this, &FaultHistoryScreen::attach);
    connect(&m_connection, &SuitConnection::sessionClosed, this, &FaultHistoryScreen::rebuild);
    if (m_recorder)
        connect(m_recorder, &runtime::FaultHistoryRecorder::changed, this, &FaultHistoryScreen::rebuild);
    if (m_connection.session())
        attach(m_connection.session());
    rebuild();
}

void FaultHistoryScreen::attach(runtime::SuitSession *session)
{
    // The rows change with a fault (the recorder's changed() when it keeps them); a state change
    // (several per assisted lift) only moves the summary and the button, so the stored history,
    // up to kStoredRowsShown wrapped rows, is not read and laid out again on the GUI thread then.
    connect(session, &runtime::SuitSession::faultRaised, this, &FaultHistoryScreen::rebuild);
    connect(session, &runtime::SuitSession::controllerStateChanged, this,
            [this] { summarise(m_rows, m_storageError); });
    rebuild();
}

QList<FaultHistoryScreen::Row> FaultHistoryScreen::sessionRows() const
{
    QList<Row> rows;
    const runtime::SuitSession *s = m_connection.session();
    if (!s)
        return rows;
    const control::TimeUs nowUs = s->nowUs();
    const QDateTime now = QDateTime::currentDateTime();
    const std::vector<runtime::SessionFault> &faults = s->faults();
    for (auto it = faults.rbegin(); it != faults.rend(); ++it) // newest first
        rows.append(Row{now.addMSecs(-(nowUs - it->atUs) / 1000), double(it->atUs) / 1e6, it->code,
                        it->description, it->record.value, it->record.limit, QString(), QString(), true});
    return rows;
}

QList<FaultHistoryScreen::Row> FaultHistoryScreen::storedRows(QString *error) const
{
    QList<Row> rows;
    const storage::FaultLog log(m_recorder->database().connection());
    const qint64 current = m_connection.session() ? m_recorder->storedSessionId() : 0;
    for (const storage::StoredFault &f : log.recent(kStoredRowsShown, error)) {
        const QString acknowledged =
            f.acknowledged() ? tr("%1 by %2").arg(clock(f.acknowledgedUtc), f.acknowledgedBy) : tr("not yet");
        const QString session = tr("%1, opened %2").arg(f.connection, clock(f.sessionOpenedUtc));
        rows.append(Row{f.fault.whenUtc, f.fault.sessionTimeS, f.fault.code, f.fault.description,
                        f.fault.value, f.fault.limit, acknowledged, session,
                        current > 0 && f.suitSessionId == current});
    }
    return rows;
}

void FaultHistoryScreen::rebuild()
{
    QString storageError;
    // Stored rows while the recorder keeps them; the session's own list when it cannot.
    const bool stored = m_recorder && m_recorder->lastError().isEmpty();
    m_rows = stored ? storedRows(&storageError) : sessionRows();
    fill(m_rows);
    m_storageError =
        !storageError.isEmpty() ? storageError : (m_recorder ? m_recorder->lastError() : QString());
    summarise(m_rows, m_storageError);
}

void FaultHistoryScreen::fill(const QList<Row> &rows)
{
    if (!m_connection.session() && !(m_recorder && m_recorder->lastError().isEmpty()))
        return; // the closed session's own rows stay on screen until the next one
    m_table->setRowCount(int(rows.size()));
    for (int row = 0; row < rows.size(); ++row) {
        const Row &r = rows[row];
        const control::FaultCode code = codeNamed(r.code);
        const QStringList cells{clock(r.at),
                                tr("%1 s").arg(r.sessionTimeS, 0, 'f', 3),
                                r.code,
                                r.sentence.isEmpty() ? faultSentence(code) : r.sentence,
                                faultQuantity(code, r.value),
                                hasLimit(code) ? faultQuantity(code, r.limit) : tr("—"),
                                r.acknowledged,
                                r.session};
        for (int c = 0; c < ColumnCount; ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (c == Value || c == Limit)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            if (!r.current) // an earlier session's: history, not what the suit does now
                item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
            m_table->setItem(row, c, item);
        }
    }
    m_table->resizeRowsToContents();
}

void FaultHistoryScreen::summarise(const QList<Row> &rows, const QString &storageError)
{
    const int current = int(std::count_if(rows.begin(), rows.end(), [](const Row &r) { return r.current; }));
    const int earlier = int(rows.size()) - current;
    const QString kept = earlier > 0
                             ? QLatin1Char(' ') + tr("%n from earlier suit sessions below.", nullptr, earlier)
                             : QString();
    const QString problem = storageError.isEmpty() ? QString() : QLatin1Char('\n') + storageError;
    runtime::SuitSession *s = m_connection.session();
    if (!s) {
        m_acknowledge->setEnabled(false);
        if (m_recorder)
            m_summary->setText(tr("Not connected.") + kept + problem);
        else
            m_summary->setText((m_table->rowCount() > 0
                                    ? tr("Not connected. The faults below are from the last session.")
                                    : tr("Not connected.")) +
                               problem);
        return;
    }
    const runtime::SessionStatus st = s->status();
    const bool latched = st.controllerState == control::ControllerState::Fault ||
                         st.controllerState == control::ControllerState::EStop;
    m_acknowledge->setEnabled(latched);
    QString text;
    if (current == 0)
        text = tr("No fault in this session.");
    else if (latched)
        text = (current == 1 ? tr("1 fault in this session. Latched now: %1")
                             : tr("%1 faults in this session. Latched now: %2").arg(current))
                   .arg(st.latchedFault != control::FaultCode::None ? faultSentence(st.latchedFault)
                                                                    : displayName(st.controllerState));
    else
        text = current == 1 ? tr("1 fault in this session, none latched now.")
                            : tr("%1 faults in this session, none latched now.").arg(current);
    m_summary->setText(text + kept + problem);
}

} // namespace sare::ui
