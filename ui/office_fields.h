// The office archive's server in the settings dialog (Archive tab): host, port, database and
// user. No password field: libpq reads the password from ~/.pgpass, and the note says so.
// All fields empty means no office archive.
#pragma once

#include <QGroupBox>
#include <QString>

#include "app/archive/office_uri.h"

class QLabel;
class QLineEdit;
class QSpinBox;

namespace nf::ui {

class OfficeFields : public QGroupBox {
    Q_OBJECT
public:
    explicit OfficeFields(QWidget* parent = nullptr);

    archive::OfficeConnection connection() const;
    void setConnection(const archive::OfficeConnection& c);
    /// Nothing entered (no office archive).
    bool isEmpty() const;
    /// "" or what is wrong (also shown under the fields); empty fields are no problem.
    QString problem() const;
    void retranslate();

signals:
    void edited();

private:
    void revalidate();

    QLabel *hostLabel_ = nullptr, *portLabel_ = nullptr, *databaseLabel_ = nullptr, *userLabel_ = nullptr;
    QLineEdit *host_ = nullptr, *database_ = nullptr, *user_ = nullptr;
    QSpinBox* port_ = nullptr;
    QLabel *error_ = nullptr, *note_ = nullptr;
};

}  // namespace nf::ui
