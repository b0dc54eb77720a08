// Settings: display unit and language, the default site, the instrument profile and the
// archive location. Every entry is checked as it is typed (latitude and longitude accept
// decimal degrees or DMS); an error shows next to its field and disables OK. OK writes
// AppSettings and reports what changed, so the main window can switch language, re-format
// results or reopen the archive without a restart.
#pragma once

#include <QDialog>
#include <QMap>

#include "app/settings/app_settings.h"
#include "devices/gnss/gnss_receiver.h"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QCheckBox;
class QTabWidget;

namespace nf::ui {

class OfficeFields;

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    struct Changes {
        bool language = false;
        bool angleUnit = false;
        bool site = false;
        bool instrument = false;
        bool archivePath = false;
        bool openGlPlots = false;  ///< takes effect at the next start
        bool any() const { return language || angleUnit || site || instrument || archivePath || openGlPlots; }
    };

    explicit SettingsDialog(nf::op::AppSettings& settings, QWidget* parent = nullptr);
    ~SettingsDialog() override;

    /// What the last OK changed (all false before, or after Cancel).
    Changes changes() const { return changes_; }
    /// The first field error on show, empty when every entry is valid.
    QString firstError() const;
    QPushButton* okButton() const;
    /// Where "Browse" starts and what it proposes (tests set the path directly instead).
    void setArchivePathText(const QString& path);

    /// Where "Position from GNSS…" gets its receiver (the NMEA one by default; tests set a fake).
    void setGnssReceiverFactory(nf::devices::GnssReceiverFactory factory) { gnssFactory_ = std::move(factory); }
    QPushButton* gnssButton() const { return gnssButton_; }

    /// Writes the settings, records the changes and emits the signals below, then closes.
    void accept() override;

signals:
    void languageChanged(const QString& code);
    void angleUnitChanged(nf::units::AngleUnit unit);
    void archivePathChanged(const QString& path);
    void siteChanged();
    void instrumentChanged();

protected:
    void changeEvent(QEvent* event) override;

private:
    enum class Field {
        Latitude,
        Longitude,
        Tilt,
        ScaleFactor,
        Arw,
        CountsPerTurn,
        SampleRate,
        TableRate,
        Archive,
        Instrument
    };

    QLineEdit* addLine(QFormLayout* form, Field field, const char* objectName, QLabel*& label);
    void load();
    void revalidate();
    void setError(Field field, const QString& message);
    void setHint(Field field, const QString& hint);
    void browseArchive();
    void positionFromGnss();
    void retranslate();
    bool readSite(nf::op::SiteSettings& site) const;
    bool readInstrument(nf::Instrument& instrument) const;

    nf::op::AppSettings& settings_;
    Changes changes_;

    QTabWidget* tabs_ = nullptr;
    QLabel *unitLabel_ = nullptr, *languageLabel_ = nullptr, *siteNote_ = nullptr;
    QComboBox* unit_ = nullptr;
    QComboBox* language_ = nullptr;
    QCheckBox* openGl_ = nullptr;
    QLabel *siteNameLabel_ = nullptr, *latitudeLabel_ = nullptr, *longitudeLabel_ = nullptr, *heightLabel_ = nullptr;
    QLineEdit* siteName_ = nullptr;
    QLineEdit* latitude_ = nullptr;
    QLineEdit* longitude_ = nullptr;
    QDoubleSpinBox* height_ = nullptr;
    QPushButton* gnssButton_ = nullptr;
    nf::devices::GnssReceiverFactory gnssFactory_ = nf::devices::makeNmeaGnssReceiver;
    QLabel *tiltLabel_ = nullptr, *scaleLabel_ = nullptr, *arwLabel_ = nullptr, *countsLabel_ = nullptr,
           *sampleLabel_ = nullptr, *rateLabel_ = nullptr;
    QLineEdit *tilt_ = nullptr, *scale_ = nullptr, *arw_ = nullptr, *counts_ = nullptr, *sampleRate_ = nullptr,
              *tableRate_ = nullptr;
    QLabel* characterisation_ = nullptr;  // read-only: the stored gyro characterisation
    QLabel* archiveLabel_ = nullptr;
    QLineEdit* archive_ = nullptr;
    QPushButton* archiveBrowse_ = nullptr;
    QPushButton* archiveDefault_ = nullptr;
    QLabel* archiveNote_ = nullptr;
    OfficeFields* office_ = nullptr;  // the office archive's server
    QMap<Field, QLabel*> errors_;
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace nf::ui
