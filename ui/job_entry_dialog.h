// The common frame of the orientation job's dialogs: fields above, a red line for what is
// wrong, OK and Cancel. OK reads the fields (a text that cannot be read names its field) and
// hands the entry to the application, which validates and applies it; the dialog closes only
// when both said yes, so a bad entry changes nothing and the operator can correct it.
#pragma once

#include <QDialog>

class QLabel;
class QVBoxLayout;
class QDialogButtonBox;

namespace nf::ui {

class JobEntryDialog : public QDialog {
    Q_OBJECT
public:
    explicit JobEntryDialog(QWidget* parent = nullptr);

    /// What was wrong with the last OK ("" when nothing was).
    QString errorText() const;
    /// OK: submit() and close when it returns "".
    void tryAccept();

protected:
    /// Read the fields and hand the entry on; "" or what is wrong.
    virtual QString submit() = 0;
    /// Where subclasses put their fields (above the error line).
    QVBoxLayout* fieldsLayout() const { return fields_; }

private:
    QVBoxLayout* fields_;
    QLabel* error_;
    QDialogButtonBox* buttons_;
};

}  // namespace nf::ui
