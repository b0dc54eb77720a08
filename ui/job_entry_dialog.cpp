#include "ui/job_entry_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace nf::ui {

JobEntryDialog::JobEntryDialog(QWidget* parent) : QDialog(parent) {
    auto* box = new QVBoxLayout(this);
    fields_ = new QVBoxLayout;
    box->addLayout(fields_);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("entryError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #c62828;"));
    error_->hide();
    box->addWidget(error_);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    box->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &JobEntryDialog::tryAccept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString JobEntryDialog::errorText() const { return error_->text(); }

void JobEntryDialog::tryAccept() {
    const QString e = submit();
    error_->setText(e);
    error_->setVisible(!e.isEmpty());
    if (e.isEmpty()) accept();
}

}  // namespace nf::ui
