#pragma once
// Rows of a site's database copied into the study database (docs/multisite.md): each under its
// global id, uid = "<site database id>/<table>/<row id at the site>", with its site, its foreign
// keys turned from the site's row ids into the study's by those uids. A row the study already
// holds under its uid is brought up to date (a trial resumed and finished since the last push)
// or left alone when identical, so pushing again never makes a second copy.

#include <QHash>
#include <QSqlDatabase>
#include <QSqlRecord>
#include <QString>
#include <QStringList>
#include <QVariantList>

#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace sare::study {

struct PushedTable {
    QString table;
    std::vector<std::pair<QString, QString>> references; // column -> the table it names a row of
};

// The tables a push copies, parents before children.
const PushedTable &pushedTable(const QString &table);

struct RowCounts {
    int inserted = 0;
    int updated = 0;
    int unchanged = 0;
    bool anyChange() const { return inserted + updated > 0; }
};

class PushedRows {
public:
    // `adjust` may change a row's values before it is written (a file's path in the store).
    using Adjust = std::function<bool(qint64 localId, QSqlRecord &values, QString *error)>;

    PushedRows(QSqlDatabase &site, QSqlDatabase &server, QString siteDatabaseId, qint64 siteId);

    QString uidOf(const QString &table, qint64 localId) const;
    // The study's id of a site row pushed before (in this transaction or an earlier push).
    std::optional<qint64> serverIdOf(const QString &table, qint64 localId, QString *error);

    // The site's rows of `table` WHERE `where` (with `binds`), in id order. nullopt with *error.
    std::optional<std::vector<QSqlRecord>> siteRows(const QString &table, const QString &where,
                                                    const QVariantList &binds, QString *error) const;
    // Copies rows read by siteRows; counts what happened to them in `counts`.
    bool copy(const PushedTable &spec, const std::vector<QSqlRecord> &rows, RowCounts &counts, QString *error,
              const Adjust &adjust = {});

    // Forgets the ids learnt since the last commit (the transaction that made them rolled back).
    void forgetUncommitted() { m_ids.clear(); }

private:
    QSqlDatabase &m_site;
    QSqlDatabase &m_server;
    QString m_databaseId;
    qint64 m_siteId;
    QHash<QString, qint64> m_ids; // uid -> study id
};

} // namespace sare::study
