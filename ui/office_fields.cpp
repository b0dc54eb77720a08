#include "ui/office_fields.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

namespace nf::ui {

OfficeFields::OfficeFields(QWidget* parent) : QGroupBox(parent) {
    setObjectName(QStringLiteral("officeFields"));
    auto* form = new QFormLayout(this);
    const auto line = [&](QLabel*& label, QLineEdit*& edit, const char* name) {
        label = new QLabel(this);
        edit = new QLineEdit(this);
        edit->setObjectName(QString::fromLatin1(name));
        label->setBuddy(edit);
        form->addRow(label, edit);
        connect(edit, &QLineEdit::textChanged, this, &OfficeFields::revalidate);
    };
    line(hostLabel_, host_, "officeHost");
    portLabel_ = new QLabel(this);
    port_ = new QSpinBox(this);
    port_->setObjectName(QStringLiteral("officePort"));
    port_->setRange(1, 65535);
    port_->setValue(5432);
    portLabel_->setBuddy(port_);
    form->addRow(portLabel_, port_);
    connect(port_, &QSpinBox::valueChanged, this, &OfficeFields::revalidate);
    line(databaseLabel_, database_, "officeDatabase");
    line(userLabel_, user_, "officeUser");
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("officeError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    error_->hide();
    form->addRow(error_);
    note_ = new QLabel(this);
    note_->setWordWrap(true);
    form->addRow(note_);
    retranslate();
}

void OfficeFields::retranslate() {
    setTitle(tr("Office archive (PostgreSQL)"));
    hostLabel_->setText(tr("&Host:"));
    host_->setPlaceholderText(tr("server name, address or socket directory"));
    portLabel_->setText(tr("P&ort:"));
    databaseLabel_->setText(tr("&Database:"));
    userLabel_->setText(tr("&User:"));
    user_->setPlaceholderText(tr("your login name"));
    note_->setText(
        tr("The password is not stored here: put it in ~/.pgpass (one line "
           "host:port:database:user:password, readable by you only)."));
    revalidate();
}

archive::OfficeConnection OfficeFields::connection() const {
    return {host_->text().trimmed(), port_->value(), database_->text().trimmed(), user_->text().trimmed()};
}

void OfficeFields::setConnection(const archive::OfficeConnection& c) {
    host_->setText(c.host);
    port_->setValue(c.port);
    database_->setText(c.database);
    user_->setText(c.user);
}

bool OfficeFields::isEmpty() const {
    const archive::OfficeConnection c = connection();
    return c.host.isEmpty() && c.database.isEmpty() && c.user.isEmpty();
}

QString OfficeFields::problem() const {
    if (isEmpty()) return {};
    const archive::OfficeConnection c = connection();
    if (c.host.isEmpty()) return tr("Office archive: enter the server's host.");
    if (c.database.isEmpty()) return tr("Office archive: enter the database.");
    if (c.database.contains(QLatin1Char('/'))) return tr("Office archive: a database name has no '/'.");
    return {};
}

void OfficeFields::revalidate() {
    const QString p = problem();
    error_->setText(p);
    error_->setVisible(!p.isEmpty());
    emit edited();
}

}  // namespace nf::ui
