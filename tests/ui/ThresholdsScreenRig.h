#pragma once
// ThresholdsScreen on a connected simulated suit with a database in a temporary
// folder, for the thresholds screen's GUI tests (tst_thresholdsscreen,
// tst_thresholdsscreenkeys): typing into the value editor as an operator
// would, and screenshots under the build tree.

#include "app/studio/StudioSessionFactory.h"
#include "core/control/ParameterSetJson.h"
#include "core/storage/StudioDatabase.h"
#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"
#include "tests/ui/ParameterTableEditing.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"
#include "ui/WindowCapture.h"
#include "ui/screens/AuditTrailView.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ParameterSetBar.h"
#include "ui/screens/ParameterTableModel.h"
#include "ui/screens/ThresholdsScreen.h"

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace sare;

namespace thresholds_rig {

const QString activation = QStringLiteral("activation_pressure_kpa");
const QString followGain = QStringLiteral("follow_gain_mm_per_pct");

// One screen on a connected simulated suit, with a database in a temporary folder.
struct Rig {
    QTemporaryDir dir;
    studio::StudioSessionFactory factory;
    devices::LiveSignals live;
    ui::SuitConnection connection{factory, live};
    ui::LiveHistory history{live}; // the one drainer, as in the program
    std::unique_ptr<storage::StudioDatabase> db;
    std::unique_ptr<ui::ThresholdsScreen> screen;

    bool start(bool withDatabase = true, bool connectFirst = true)
    {
        QString error;
        if (withDatabase) {
            db = storage::StudioDatabase::open(dir.filePath(QStringLiteral("studio.sqlite")), &error);
            if (!db) {
                qWarning("%s", qPrintable(error));
                return false;
            }
        }
        if (connectFirst && !connectSuit())
            return false;
        screen = std::make_unique<ui::ThresholdsScreen>(connection, db.get());
        screen->setOperator(control::Actor{QStringLiteral("Dr Test"), control::ParameterRole::Engineer});
        screen->resize(1280, 800);
        screen->show();
        return QTest::qWaitForWindowExposed(screen.get());
    }
    bool connectSuit()
    {
        QString error;
        if (connection.connectTo(QStringLiteral("sim"), &error))
            return true;
        qWarning("%s", qPrintable(error));
        return false;
    }
    runtime::SuitSession &session() { return *connection.session(); }
    template <typename T> T *find(const char *name) { return screen->findChild<T *>(QLatin1String(name)); }
    QString text(const char *label) { return find<QLabel>(label)->text(); }

    // Types into the table's value editor as an operator would, then presses Enter.
    QString typeValue(const QString &key, const QString &typed)
    {
        QLineEdit *editor = test::openValueEditor(find<QTableView>("parameterTable"), key);
        if (!editor)
            return QStringLiteral("no editor");
        QTest::keyClicks(editor, typed);
        const QString whileTyping = text("editReason");
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents(); // the delegate commits Enter through a queued call
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // the closed editor goes
        return whileTyping;
    }
    void screenshot(const QString &name)
    {
        QApplication::processEvents();
        const QString path = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots/") + name +
                             QStringLiteral(".png");
        QDir().mkpath(QFileInfo(path).absolutePath());
        const QString error = ui::captureWidgetToPng(screen.get(), path);
        QVERIFY2(error.isEmpty(), qPrintable(error));
    }
};

} // namespace thresholds_rig

using namespace thresholds_rig;
