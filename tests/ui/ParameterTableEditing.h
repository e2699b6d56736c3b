#pragma once
// Opens the Thresholds screen's value editor for one parameter, as an operator's double-click
// would: the screen tests type into it and press Enter themselves.
#include "ui/screens/ParameterTableModel.h"

#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTableView>

namespace sare::test {

// The editor, with its text selected; nullptr when none opened.
inline QLineEdit *openValueEditor(QTableView *table, const QString &key)
{
    auto *proxy = qobject_cast<QSortFilterProxyModel *>(table->model());
    auto *model = qobject_cast<ui::ParameterTableModel *>(proxy->sourceModel());
    const QModelIndex index =
        proxy->mapFromSource(model->index(model->rowOf(key), ui::ParameterTableModel::Value));
    table->setCurrentIndex(index);
    table->edit(index);
    auto *editor = table->findChild<QLineEdit *>(QStringLiteral("parameterValueEditor"));
    if (editor)
        editor->selectAll();
    return editor;
}

} // namespace sare::test
