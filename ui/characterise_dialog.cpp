#include "ui/characterise_dialog.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QColor>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QLocale>
#include <QLogValueAxis>
#include <QPen>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "app/presentation/planning.h"
#include "app/settings/app_settings.h"
#include "core/units.h"

namespace nf::ui {
namespace {

constexpr int kProgressSteps = 1000;
constexpr int kFittedLinePoints = 60;

// The user's units: deg/sqrt(h) for the ARW, deg/h for the rates.
double toDegPerHour(double rad_s) { return units::radPerSecToDegPerHour(rad_s); }

QString number(double v) { return QString::number(v, 'g', 3); }

}  // namespace

CharacteriseDialog::CharacteriseDialog(op::AppSettings& settings, QWidget* parent)
    : QDialog(parent), settings_(settings) {
    setObjectName(QStringLiteral("characteriseDialog"));
    intro_ = new QLabel(this);
    intro_->setWordWrap(true);
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("characteriseFiles"));
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    list_->setMaximumHeight(90);
    add_ = new QPushButton(this);
    add_->setObjectName(QStringLiteral("characteriseAdd"));
    fromArchive_ = new QPushButton(this);
    fromArchive_->setObjectName(QStringLiteral("characteriseFromArchive"));
    remove_ = new QPushButton(this);
    run_ = new QPushButton(this);
    run_->setObjectName(QStringLiteral("characteriseRun"));
    run_->setDefault(true);
    cancel_ = new QPushButton(this);
    cancel_->setObjectName(QStringLiteral("characteriseCancel"));
    progress_ = new QProgressBar(this);
    progress_->setRange(0, kProgressSteps);
    progress_->setValue(0);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("characteriseError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_->hide();
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("characteriseSummary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* chart = new QChart;
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chartView_ = new QChartView(chart, this);
    chartView_->setRenderHint(QPainter::Antialiasing);
    chartView_->setMinimumSize(520, 300);

    table_ = new QTableWidget(3, 4, this);
    table_->setObjectName(QStringLiteral("characteriseTable"));
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setMaximumHeight(130);

    store_ = new QPushButton(this);
    store_->setObjectName(QStringLiteral("characteriseStore"));
    close_ = new QPushButton(this);

    auto* fileButtons = new QVBoxLayout;
    fileButtons->addWidget(add_);
    fileButtons->addWidget(fromArchive_);
    fileButtons->addWidget(remove_);
    fileButtons->addStretch();
    auto* files = new QHBoxLayout;
    files->addWidget(list_, 1);
    files->addLayout(fileButtons);
    auto* runRow = new QHBoxLayout;
    runRow->addWidget(run_);
    runRow->addWidget(cancel_);
    runRow->addWidget(progress_, 1);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(summary_, 1);
    bottom->addWidget(store_);
    bottom->addWidget(close_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro_);
    layout->addLayout(files);
    layout->addLayout(runRow);
    layout->addWidget(error_);
    layout->addWidget(chartView_, 1);
    layout->addWidget(table_);
    layout->addLayout(bottom);

    connect(add_, &QPushButton::clicked, this, &CharacteriseDialog::browse);
    connect(fromArchive_, &QPushButton::clicked, this, &CharacteriseDialog::chooseArchivedSession);
    connect(remove_, &QPushButton::clicked, this, &CharacteriseDialog::removeSelected);
    connect(list_, &QListWidget::itemSelectionChanged, this, &CharacteriseDialog::updateButtons);
    connect(run_, &QPushButton::clicked, this, [this] {
        if (QString e = run(); !e.isEmpty()) setError(e);
    });
    connect(cancel_, &QPushButton::clicked, this, &CharacteriseDialog::cancel);
    connect(store_, &QPushButton::clicked, this, [this] {
        if (QString e = store(); !e.isEmpty()) setError(e);
    });
    connect(close_, &QPushButton::clicked, this, &QDialog::reject);
    connect(&runner_, &op::CharacterisationRunner::progress, this,
            [this](double f) { progress_->setValue(static_cast<int>(std::lround(f * kProgressSteps))); });
    connect(&runner_, &op::CharacterisationRunner::succeeded, this, [this](const op::Characterisation& c) {
        showCharacterisation(c);
        emit finished(true);
    });
    connect(&runner_, &op::CharacterisationRunner::failed, this, &CharacteriseDialog::onFailed);
    connect(&runner_, &op::CharacterisationRunner::cancelled, this,
            [this] { onFailed(tr("Cancelled: nothing was changed.")); });
    retranslate();
    fillChart();
    fillTable();
    updateButtons();
    resize(900, 700);
}

CharacteriseDialog::~CharacteriseDialog() = default;

void CharacteriseDialog::addFiles(const QStringList& paths) {
    for (const QString& p : paths)
        if (list_->findItems(p, Qt::MatchExactly).isEmpty()) list_->addItem(p);
    updateButtons();
}

QStringList CharacteriseDialog::files() const {
    QStringList out;
    for (int i = 0; i < list_->count(); ++i) out << list_->item(i)->text();
    return out;
}

QString CharacteriseDialog::run() {
    op::CharacterisationSetup setup;
    // A CSV recording carries no header: it was made with this instrument at the default site.
    op::CsvContext csv;
    csv.instrument = settings_.instrument();
    csv.site.name = settings_.defaultSite().name.toStdString();
    csv.site.latitude_rad = settings_.defaultSite().latitude_rad;
    setup.csv = csv;
    if (QString e = runner_.start(files(), setup); !e.isEmpty()) return e;
    progress_->setValue(0);
    error_->hide();
    updateButtons();
    return {};
}

QString CharacteriseDialog::runArchivedSession(qint64 sessionId) {
    if (QString e = runner_.startArchivedSession(settings_.archivePath(), sessionId); !e.isEmpty()) return e;
    progress_->setValue(0);
    error_->hide();
    updateButtons();
    return {};
}

void CharacteriseDialog::chooseArchivedSession() {
    QList<op::ArchivedSessionChoice> choices;
    if (QString e = op::archivedSessionChoices(settings_.archivePath(), choices); !e.isEmpty()) {
        setError(tr("The archive cannot be read: %1").arg(e));
        return;
    }
    if (choices.isEmpty()) {
        setError(tr("The archive holds no session to characterise."));
        return;
    }
    QDialog picker(this);
    picker.setWindowTitle(tr("Characterise an archived session"));
    auto* sessions = new QListWidget(&picker);
    sessions->setObjectName(QStringLiteral("characteriseArchivedSessions"));
    for (const op::ArchivedSessionChoice& c : choices) {
        auto* item = new QListWidgetItem(c.label, sessions);
        item->setData(Qt::UserRole, c.id);
    }
    sessions->setCurrentRow(0);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &picker);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Characterise"));
    connect(buttons, &QDialogButtonBox::accepted, &picker, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &picker, &QDialog::reject);
    connect(sessions, &QListWidget::itemDoubleClicked, &picker, &QDialog::accept);
    auto* layout = new QVBoxLayout(&picker);
    layout->addWidget(new QLabel(tr("The session's raw samples are read from the archive (%1); the archive is "
                                    "not changed.")
                                     .arg(settings_.archivePath()),
                                 &picker));
    layout->addWidget(sessions);
    layout->addWidget(buttons);
    picker.resize(560, 360);
    if (picker.exec() != QDialog::Accepted || !sessions->currentItem()) return;
    if (QString e = runArchivedSession(sessions->currentItem()->data(Qt::UserRole).toLongLong()); !e.isEmpty())
        setError(e);
}

void CharacteriseDialog::cancel() { runner_.cancel(); }

bool CharacteriseDialog::isRunning() const { return runner_.isRunning(); }

void CharacteriseDialog::onFailed(const QString& message) {
    setError(message);
    progress_->setValue(0);
    updateButtons();
    emit finished(false);
}

void CharacteriseDialog::setError(const QString& message) {
    error_->setText(message);
    error_->setVisible(!message.isEmpty());
}

QString CharacteriseDialog::errorText() const { return error_->isHidden() ? QString() : error_->text(); }

void CharacteriseDialog::showCharacterisation(const op::Characterisation& c) {
    shown_ = c;
    storedShown_ = false;
    setError({});
    progress_->setValue(kProgressSteps);
    fillChart();
    fillTable();
    updateButtons();
}

QString CharacteriseDialog::store() {
    if (!shown_) return tr("Nothing to store: characterise a recording first.");
    op::StoredCharacterisation s;
    s.fit = shown_->fit;
    s.duration_s = shown_->duration_s;
    s.date = QDateTime::currentDateTimeUtc();
    s.sha256 = shown_->sha256;
    if (QString e = settings_.setCharacterisation(s); !e.isEmpty()) return tr("The figures were not stored: %1").arg(e);
    settings_.sync();
    storedShown_ = true;
    setError({});
    fillTable();
    updateButtons();
    emit stored();
    return {};
}

QString CharacteriseDialog::profileLine(const std::optional<op::StoredCharacterisation>& stored) {
    if (!stored) return tr("Not characterised: the typed ARW counts (Tools ▸ Characterise gyro… measures it).");
    const AllanFit& f = stored->fit;
    return tr("Characterised on %1 from %2 (SHA-256): ARW %3 °/√h, bias instability %4 °/h, rate random walk %5 "
              "°/h/√s. The measured ARW replaces the typed one.")
        .arg(QLocale().toString(stored->date.toLocalTime(), QLocale::ShortFormat), stored->sha256.left(16))
        .arg(number(units::radPerSqrtSecToDegPerSqrtHour(op::figureInUse(f.arw))),
             number(toDegPerHour(op::figureInUse(f.biasInstability))),
             number(toDegPerHour(op::figureInUse(f.rateRandomWalk))));
}

QChart* CharacteriseDialog::chart() const { return chartView_->chart(); }

void CharacteriseDialog::browse() {
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Recordings to characterise"), QString(),
                                                            tr("Recordings (*.nfr *.csv);;All files (*)"));
    addFiles(paths);
}

void CharacteriseDialog::removeSelected() {
    qDeleteAll(list_->selectedItems());
    updateButtons();
}

void CharacteriseDialog::updateButtons() {
    const bool running = runner_.isRunning();
    add_->setEnabled(!running);
    fromArchive_->setEnabled(!running);
    remove_->setEnabled(!running && !list_->selectedItems().isEmpty());
    list_->setEnabled(!running);
    run_->setEnabled(!running && list_->count() > 0);
    cancel_->setEnabled(running);
    store_->setEnabled(!running && shown_ && !storedShown_);
}

void CharacteriseDialog::fillTable() {
    table_->setHorizontalHeaderLabels({tr("Figure"), tr("Value"), tr("95 % interval"), tr("Note")});
    struct Row {
        QString name, unit;
        const NoiseFigure* f;
        double scale;  // SI to the shown unit
    };
    const double arwScale = units::radPerSqrtSecToDegPerSqrtHour(1.0), rateScale = toDegPerHour(1.0);
    const Row rows[] = {
        {tr("Angle random walk"), tr("°/√h"), shown_ ? &shown_->fit.arw : nullptr, arwScale},
        {tr("Bias instability"), tr("°/h"), shown_ ? &shown_->fit.biasInstability : nullptr, rateScale},
        {tr("Rate random walk"), tr("°/h/√s"), shown_ ? &shown_->fit.rateRandomWalk : nullptr, rateScale},
    };
    for (int r = 0; r < 3; ++r) {
        const Row& row = rows[r];
        const NoiseFigure* f = row.f;
        const QString cells[4] = {
            row.name,
            f ? QStringLiteral("%1 %2").arg(number(f->value * row.scale), row.unit) : QStringLiteral("–"),
            f ? QStringLiteral("%1 … %2 %3").arg(number(f->low * row.scale), number(f->high * row.scale), row.unit)
              : QStringLiteral("–"),
            !f               ? QString()
            : f->resolved    ? tr("resolved")
            : !(f->high > 0) ? tr("not seen in this recording: the fit dropped this term")
                             : tr("not resolved by this recording: the upper bound counts"),
        };
        for (int c = 0; c < 4; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 1 || c == 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, c, item);
        }
    }
    if (!shown_) {
        summary_->setText(tr("Add one or more long recordings of the gyro (static, or on the turning table)."));
        return;
    }
    // One source is named (a file, or an archived session); several are counted.
    const QString what = shown_->files.size() == 1
                             ? QFileInfo(shown_->files.front()).fileName()
                             : tr("%n recording(s)", nullptr, static_cast<int>(shown_->files.size()));
    QString text = tr("%1, %2 s; SHA-256 %3")
                       .arg(what)
                       .arg(shown_->duration_s, 0, 'f', 0)
                       .arg(shown_->sha256.left(16) + QStringLiteral("…"));
    if (storedShown_) text += QLatin1Char('\n') + tr("Stored in the instrument profile.");
    summary_->setText(text);
    summary_->setToolTip(shown_->sha256);
}

void CharacteriseDialog::fillChart() {
    QChart* chart = chartView_->chart();
    chart->removeAllSeries();
    for (QAbstractAxis* a : chart->axes()) {
        chart->removeAxis(a);
        delete a;
    }
    auto* x = new QLogValueAxis;
    x->setBase(10.0);
    x->setLabelFormat(QStringLiteral("%g"));
    x->setMinorTickCount(-1);
    x->setTitleText(tr("Averaging time τ (s)"));
    auto* y = new QLogValueAxis;
    y->setBase(10.0);
    y->setLabelFormat(QStringLiteral("%g"));
    y->setMinorTickCount(-1);
    y->setTitleText(tr("Allan deviation (°/h)"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    if (!shown_ || shown_->points.empty()) {
        x->setRange(0.01, 1000.0);
        y->setRange(0.001, 10.0);
        return;
    }
    const std::vector<AllanPoint>& pts = shown_->points;
    double lo = 1e300, hi = 0.0;
    for (const AllanPoint& p : pts) {
        if (p.low_rad_s > 0) lo = std::min(lo, toDegPerHour(p.low_rad_s));
        hi = std::max(hi, toDegPerHour(p.high_rad_s));
    }
    lo = std::min(lo, hi);
    const double yMin = std::pow(10.0, std::floor(std::log10(lo))), yMax = std::pow(10.0, std::ceil(std::log10(hi)));
    const double t0 = pts.front().tau_s, t1 = pts.back().tau_s;
    x->setRange(std::pow(10.0, std::floor(std::log10(t0))), std::pow(10.0, std::ceil(std::log10(t1))));
    y->setRange(yMin, yMax > yMin ? yMax : yMin * 10.0);

    auto attach = [&](QAbstractSeries* s) {
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
    };
    auto* band = new QAreaSeries;
    auto* upper = new QLineSeries(band);  // the band owns its edges
    auto* lower = new QLineSeries(band);
    auto* adev = new QLineSeries;
    for (const AllanPoint& p : pts) {
        upper->append(p.tau_s, toDegPerHour(p.high_rad_s));
        lower->append(p.tau_s, std::max(toDegPerHour(p.low_rad_s), yMin));  // a log axis shows no zero
        adev->append(p.tau_s, toDegPerHour(p.adev_rad_s));
    }
    band->setUpperSeries(upper);
    band->setLowerSeries(lower);
    band->setName(tr("95 % confidence"));
    band->setColor(QColor(120, 150, 210, 90));
    band->setBorderColor(QColor(120, 150, 210, 160));
    attach(band);
    adev->setName(tr("Allan deviation"));
    adev->setPointsVisible(true);
    adev->setPen(QPen(QColor(0, 70, 160), 2));
    attach(adev);

    struct Fitted {
        op::AllanTerm term;
        QString name;
        QColor color;
    };
    const Fitted fitted[] = {
        {op::AllanTerm::AngleRandomWalk, tr("ARW fit (slope −½)"), QColor(200, 60, 40)},
        {op::AllanTerm::BiasInstability, tr("Bias instability fit (floor)"), QColor(40, 150, 60)},
        {op::AllanTerm::RateRandomWalk, tr("Rate random walk fit (slope +½)"), QColor(150, 60, 160)},
    };
    for (const Fitted& f : fitted) {
        auto* line = new QLineSeries;
        for (int i = 0; i < kFittedLinePoints; ++i) {
            const double tau = t0 * std::pow(t1 / t0, i / double(kFittedLinePoints - 1));
            const double v = toDegPerHour(op::fittedAllanTerm(f.term, shown_->fit, tau));
            if (v >= yMin && v <= yMax) line->append(tau, v);
        }
        if (line->count() < 2) {
            delete line;
            continue;
        }
        line->setName(f.name);
        QPen pen(f.color, 1.5);
        pen.setStyle(Qt::DashLine);
        line->setPen(pen);
        attach(line);
    }
}

void CharacteriseDialog::retranslate() {
    setWindowTitle(tr("Characterise gyro"));
    intro_->setText(
        tr("The gyro's Allan deviation (IEEE Std 952) from long recordings, static or on the turning "
           "table (the table and Earth-rate terms are removed), or from a session of the archive. A CSV "
           "recording is read with the instrument profile at the default site. The fitted figures can be stored in the "
           "instrument "
           "profile: the planner, the error budget and the estimator's fallback then use them."));
    add_->setText(tr("Add recordings…"));
    fromArchive_->setText(tr("From archive…"));
    remove_->setText(tr("Remove"));
    run_->setText(tr("Characterise"));
    cancel_->setText(tr("Cancel"));
    store_->setText(tr("Store in instrument profile"));
    close_->setText(tr("Close"));
    fillTable();
    fillChart();
}

void CharacteriseDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

}  // namespace nf::ui
