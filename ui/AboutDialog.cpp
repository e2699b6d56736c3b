#include "ui/AboutDialog.h"

#include "ui/BuildInfo.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sare::ui {

AboutDialog::AboutDialog(QWidget *parent) : QDialog(parent)
{
    setWindowTitle(tr("About SARE Studio"));
    auto *layout = new QVBoxLayout(this);

    auto *title = new QLabel(tr("<h2>SARE Studio %1</h2>"
                                "<p>Operator, trial and analysis software for the SARE soft spine-assist "
                                "exosuit: live SKS pressure and strain, the assist controller, suit fitting, "
                                "lifting trials and EMG efficiency reports.</p>"
                                "<p>SARE Studio is based in part on the work of the Qwt project "
                                "(https://qwt.sourceforge.io).</p>")
                                 .arg(QStringLiteral(SARE_VERSION)));
    title->setWordWrap(true);
    layout->addWidget(title);

    const auto versions = buildLibraryVersions();
    auto *table = new QTableWidget(int(versions.size()), 3, this);
    table->setObjectName(QStringLiteral("libraryVersions"));
    table->setHorizontalHeaderLabels({tr("Library"), tr("Version"), tr("Licence")});
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionMode(QAbstractItemView::NoSelection);
    for (int row = 0; row < versions.size(); ++row) {
        table->setItem(row, 0, new QTableWidgetItem(versions[row].library));
        table->setItem(row, 1, new QTableWidgetItem(versions[row].version));
        table->setItem(row, 2, new QTableWidgetItem(versions[row].licence));
    }
    table->horizontalHeader()->setStretchLastSection(true);
    table->resizeColumnsToContents();
    layout->addWidget(table);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(620, 380);
}

} // namespace sare::ui
