#include "app/cli/EmgBatchSummary.h"

#include "app/cli/CommandLine.h"
#include "app/cli/EmgSummaryOutput.h"
#include "app/cli/EmgSummaryRows.h"

#include <QElapsedTimer>

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace sare::cli {

namespace {

struct FileOutcome {
    QByteArray rows;  // stdout
    QByteArray notes; // stderr: the progress line, skipped channels or the failure
    std::size_t channels = 0;
    bool failed = false;
};

void write(std::FILE *stream, const QByteArray &bytes)
{
    std::fwrite(bytes.constData(), 1, std::size_t(bytes.size()), stream);
    std::fflush(stream);
}

// The file's name leads every failure line, whatever the reader's message starts with.
QString failureText(const QString &file, const QString &message)
{
    return message.startsWith(file) ? message : QStringLiteral("%1: %2").arg(file, message);
}

class Batch {
public:
    Batch(const EmgFileSummariser &summariser, const QStringList &files, int jobs, bool json, bool fatigue)
        : m_summariser(summariser), m_files(files), m_json(json), m_fatigue(fatigue),
          m_outcomes(std::size_t(files.size())), m_workers(std::min<int>(jobs, int(files.size()))),
          m_spareThreads(jobs - m_workers)
    {
    }

    // Returns the number of failed files.
    int run()
    {
        std::vector<std::jthread> workers;
        for (int w = 0; w < m_workers; ++w)
            workers.emplace_back([this] { work(); });
        printAsTheyFinish();
        return m_failed;
    }

private:
    void work()
    {
        for (;;) {
            std::size_t index = 0, extra = 0;
            {
                const std::lock_guard lock(m_mutex);
                if (m_next == std::size_t(m_files.size())) {
                    ++m_spareThreads; // this thread's share goes to the files still running
                    return;
                }
                index = m_next++;
                extra = std::size_t(m_spareThreads);
                m_spareThreads = 0;
            }
            FileOutcome outcome = summarise(m_files[qsizetype(index)], 1 + extra);
            const std::lock_guard lock(m_mutex);
            m_spareThreads += int(extra);
            m_outcomes[index] = std::move(outcome);
            m_finishedOrder.push_back(index);
            m_changed.notify_all();
        }
    }

    FileOutcome summarise(const QString &file, std::size_t threads) const
    {
        FileOutcome o;
        QElapsedTimer timer;
        timer.start();
        try {
            const EmgFileSummary s = m_summariser.summarise(file, threads);
            o.rows = m_json ? emgSummaryJsonLines(file, s, m_fatigue) : emgSummaryCsvRows(file, s);
            o.channels = s.results.size();
            for (const emg::SkippedChannel &k : s.selection.skipped)
                o.notes +=
                    QStringLiteral("  %1: skipped channel '%2': %3\n").arg(file, k.name, k.reason).toUtf8();
            if (!m_json) // a JSON line holds the reasons itself; a CSV row has only an empty cell
                for (const QString &problem : fileSpectralProblems(s))
                    o.notes += QStringLiteral("  %1: no MDF/MNF: %2\n").arg(file, problem).toUtf8();
        } catch (const EmgSummaryFailure &e) {
            o.failed = true;
            o.notes = QStringLiteral("  failed: %1\n").arg(failureText(file, e.message())).toUtf8();
        } catch (const std::exception &e) {
            // e.g. out of memory while formatting the rows: this file fails, not the run
            o = FileOutcome{};
            o.failed = true;
            o.notes =
                QStringLiteral("  failed: %1\n").arg(failureText(file, QString::fromUtf8(e.what()))).toUtf8();
        }
        const QString head =
            QStringLiteral("%1: %2, %3 s\n")
                .arg(file,
                     o.failed
                         ? QStringLiteral("FAILED")
                         : QStringLiteral("%1 channel%2").arg(o.channels).arg(o.channels == 1 ? "" : "s"))
                .arg(double(timer.nsecsElapsed()) * 1e-9, 0, 'f', 2);
        o.notes.prepend(head.toUtf8());
        return o;
    }

    // Progress in the order files finish; rows in input order, each file's as
    // soon as it and every file before it are done.
    void printAsTheyFinish()
    {
        if (!m_json)
            write(stdout, emgSummaryCsvHeader());
        const std::size_t total = m_outcomes.size();
        std::size_t reported = 0, printed = 0;
        std::unique_lock lock(m_mutex);
        while (printed < total) {
            m_changed.wait(lock, [&] { return m_finishedOrder.size() > reported; });
            QByteArray progress, rows;
            for (; reported < m_finishedOrder.size(); ++reported) {
                const FileOutcome &o = *m_outcomes[m_finishedOrder[reported]];
                progress += QStringLiteral("[%1/%2] ").arg(reported + 1).arg(total).toUtf8() + o.notes;
                m_failed += o.failed ? 1 : 0;
            }
            for (; printed < total && m_outcomes[printed]; ++printed) {
                rows += m_outcomes[printed]->rows;
                m_outcomes[printed]->rows.clear();
            }
            lock.unlock();
            write(stdout, rows);
            write(stderr, progress);
            lock.lock();
        }
    }

    const EmgFileSummariser &m_summariser;
    const QStringList &m_files;
    const bool m_json;
    const bool m_fatigue;
    std::vector<std::optional<FileOutcome>> m_outcomes;
    const int m_workers;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::size_t m_next = 0;
    int m_spareThreads;
    std::vector<std::size_t> m_finishedOrder;
    int m_failed = 0;
};

} // namespace

EmgBatchSummary::EmgBatchSummary(const EmgFileSummariser &summariser, int jobs, bool json, bool fatigue)
    : m_summariser(summariser), m_jobs(std::max(1, jobs)), m_json(json), m_fatigue(fatigue)
{
}

int EmgBatchSummary::run(const QStringList &files, int earlierFailures)
{
    QElapsedTimer timer;
    timer.start();
    const int failed = files.isEmpty() ? 0 : Batch(m_summariser, files, m_jobs, m_json, m_fatigue).run();
    const int allFailed = failed + earlierFailures;
    const QString line = QStringLiteral("sare emg summary: %1 of %2 inputs summarised, %3 failed, %4 s "
                                        "(--jobs %5)\n")
                             .arg(files.size() - failed)
                             .arg(files.size() + earlierFailures)
                             .arg(allFailed)
                             .arg(double(timer.nsecsElapsed()) * 1e-9, 0, 'f', 2)
                             .arg(m_jobs);
    write(stderr, line.toUtf8());
    return allFailed > 0 ? ExitFailure : ExitOk;
}

} // namespace sare::cli
