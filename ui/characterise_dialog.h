// Tools ▸ Characterise gyro: pick recordings (.nfr, or .csv with the instrument profile and the
// default site), or a session of the archive (its raw samples, read on the worker thread through
// a read-only connection), characterise the gyro on a worker thread (app/station/gyro_characterisation.h)
// with progress and cancel, and see the log-log Allan deviation with its 95 % confidence band
// and the fitted ARW, bias instability and rate random walk lines, and a table of the figures
// with their intervals. "Store in instrument profile" keeps the figures with the date and the
// recordings' SHA-256 in the settings. A recording that cannot be used shows why and changes
// nothing: the result shown before stays (and stays storable).
#pragma once

#include <QDialog>

#include <optional>

#include "app/settings/stored_characterisation.h"
#include "app/station/gyro_characterisation.h"

class QChart;
class QChartView;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace nf::op {
class AppSettings;
}

namespace nf::ui {

class CharacteriseDialog : public QDialog {
    Q_OBJECT
public:
    /// settings: the instrument profile and site a CSV recording is read with, and where
    /// "Store" writes.
    explicit CharacteriseDialog(op::AppSettings& settings, QWidget* parent = nullptr);
    ~CharacteriseDialog() override;

    /// Add recordings to the list (the file chooser's, and the tests').
    void addFiles(const QStringList& paths);
    QStringList files() const;
    /// Characterise the listed recordings (the Characterise button). "" or why it did not
    /// start; the outcome follows as finished().
    [[nodiscard]] QString run();
    /// Characterise a session of the settings' archive instead of the listed recordings (what
    /// "From archive…" does once a session is picked). "" or why it did not start.
    [[nodiscard]] QString runArchivedSession(qint64 sessionId);
    void cancel();
    bool isRunning() const;
    /// Show a characterisation (what a finished run does).
    void showCharacterisation(const op::Characterisation& c);
    /// Store the shown figures in the instrument profile (the Store button). "" or why not.
    [[nodiscard]] QString store();

    /// The characterisation on show; null before the first successful run.
    const op::Characterisation* shown() const { return shown_ ? &*shown_ : nullptr; }
    /// The last error ("" after a successful run).
    QString errorText() const;
    QTableWidget* table() const { return table_; }
    QChart* chart() const;
    QPushButton* storeButton() const { return store_; }
    QPushButton* runButton() const { return run_; }
    QProgressBar* progressBar() const { return progress_; }
    QPushButton* fromArchiveButton() const { return fromArchive_; }

    /// The instrument profile's line about its characterisation ("Characterised on DATE from
    /// HASH: ..." or that there is none), for the settings dialog.
    static QString profileLine(const std::optional<op::StoredCharacterisation>& stored);

signals:
    /// A run ended: ok, or failed/cancelled (errorText() says which).
    void finished(bool ok);
    /// The figures went into the instrument profile.
    void stored();

protected:
    void changeEvent(QEvent* event) override;

private:
    void browse();
    void chooseArchivedSession();
    void removeSelected();
    void onFailed(const QString& message);
    void setError(const QString& message);
    void updateButtons();
    void fillTable();
    void fillChart();
    void retranslate();

    op::AppSettings& settings_;
    op::CharacterisationRunner runner_;
    std::optional<op::Characterisation> shown_;
    bool storedShown_ = false;  // the shown figures are the profile's now
    QLabel* intro_ = nullptr;
    QListWidget* list_ = nullptr;
    QPushButton *add_ = nullptr, *fromArchive_ = nullptr, *remove_ = nullptr, *run_ = nullptr, *cancel_ = nullptr,
                *store_ = nullptr, *close_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* summary_ = nullptr;
    QChartView* chartView_ = nullptr;
    QTableWidget* table_ = nullptr;
};

}  // namespace nf::ui
