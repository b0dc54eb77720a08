#include "ui/job_dock.h"

#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/qa_light.h"

namespace nf::ui {
namespace {

enum RunColumn { ColId, ColLine, ColGroup, ColT, ColBeta, ColTrue, ColGrid, ColSigma, ColStatus, ColFlags, ColCount };

QTableWidgetItem* cell(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return item;
}

// A label in a font `scale` times the default, bold or not.
QLabel* label(QWidget* parent, const char* name, double scale, bool bold) {
    auto* l = new QLabel(parent);
    l->setObjectName(QLatin1String(name));
    QFont f = l->font();
    f.setPointSizeF(f.pointSizeF() * scale);
    f.setBold(bold);
    l->setFont(f);
    return l;
}

QTableWidget* newTable(int columns, QWidget* parent) {
    auto* t = new QTableWidget(0, columns, parent);
    t->verticalHeader()->hide();
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->setSelectionMode(QAbstractItemView::SingleSelection);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->horizontalHeader()->setStretchLastSection(true);
    return t;
}

}  // namespace

JobDock::JobDock(QWidget* parent) : QDockWidget(parent) {
    setObjectName(QStringLiteral("jobDock"));
    auto* body = new QWidget(this);
    auto* box = new QVBoxLayout(body);

    title_ = label(body, "jobTitle", 1.0, true);
    settings_ = label(body, "jobSettings", 1.0, false);
    settings_->setWordWrap(true);
    next_ = label(body, "jobNextStep", 1.2, true);
    next_->setWordWrap(true);
    box->addWidget(title_);
    box->addWidget(settings_);
    box->addWidget(next_);

    // The grid azimuth first after the next step: what the surveyor came for.
    finalBox_ = new QGroupBox(body);
    auto* fb = new QVBoxLayout(finalBox_);
    finalLine_ = label(finalBox_, "jobFinalLine", 1.0, false);
    finalAzimuth_ = label(finalBox_, "jobFinalAzimuth", 2.2, true);
    finalAzimuth_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    finalSigma_ = label(finalBox_, "jobFinalSigma", 1.3, false);
    finalBack_ = new QLabel(finalBox_);
    finalBack_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* azRow = new QHBoxLayout;
    azRow->addWidget(finalAzimuth_);
    azRow->addWidget(finalSigma_);
    azRow->addStretch(1);
    fb->addWidget(finalLine_);
    fb->addLayout(azRow);
    fb->addWidget(finalBack_);
    box->addWidget(finalBox_);

    runsBox_ = new QGroupBox(body);
    auto* rb = new QVBoxLayout(runsBox_);
    runs_ = newTable(ColCount, runsBox_);
    runs_->setObjectName(QStringLiteral("jobRuns"));
    runs_->setContextMenuPolicy(Qt::CustomContextMenu);
    runs_->setMinimumHeight(180);
    connect(runs_, &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        const int row = runs_->rowAt(at.y());
        if (row < 0) return;
        QMenu* menu = runMenu(row);
        menu->setAttribute(Qt::WA_DeleteOnClose);
        menu->popup(runs_->viewport()->mapToGlobal(at));
    });
    rb->addWidget(runs_);
    box->addWidget(runsBox_, 1);

    constantBox_ = new QGroupBox(body);
    auto* cf = new QFormLayout(constantBox_);
    auto addRow = [&](QLabel*& name, QLabel*& value, const char* objectName) {
        name = new QLabel(constantBox_);
        value = new QLabel(constantBox_);
        value->setObjectName(QLatin1String(objectName));
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        cf->addRow(name, value);
    };
    addRow(beforeName_, before_, "jobConstantBefore");
    addRow(afterName_, after_, "jobConstantAfter");
    addRow(driftName_, drift_, "jobConstantDrift");
    addRow(appliedName_, applied_, "jobConstantApplied");
    box->addWidget(constantBox_);
    checksBox_ = new QGroupBox(body);
    checksLayout_ = new QVBoxLayout(checksBox_);
    box->addWidget(checksBox_);

    linesBox_ = new QGroupBox(body);
    auto* lb = new QVBoxLayout(linesBox_);
    stations_ = new QLabel(linesBox_);
    stations_->setWordWrap(true);
    stations_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    lines_ = newTable(4, linesBox_);
    lines_->setObjectName(QStringLiteral("jobLines"));
    lines_->setMaximumHeight(110);
    lb->addWidget(stations_);
    lb->addWidget(lines_);
    box->addWidget(linesBox_);

    notes_ = new QLabel(body);
    notes_->setWordWrap(true);
    notes_->setStyleSheet(QStringLiteral("color: #757575;"));
    box->addWidget(notes_);

    // Wide enough for the large DMS azimuth and the lights; the runs table scrolls for the rest,
    // so that the live plots keep a readable width beside it on a 1280-pixel screen.
    body->setMinimumWidth(440);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setWidget(scroll);
    retranslate();
}

void JobDock::retranslate() {
    setWindowTitle(tr("Orientation job"));
    finalBox_->setTitle(tr("Grid azimuth"));
    runsBox_->setTitle(tr("Runs (right-click to reject or accept)"));
    runs_->setHorizontalHeaderLabels({tr("#"), tr("Line"), tr("Group"), tr("T"), tr("β"), tr("A_t"), tr("α_t"), tr("σ"),
                                      tr("Decision"), tr("Flags")});
    constantBox_->setTitle(tr("Instrument constant Δ"));
    beforeName_->setText(tr("Δ before"));
    afterName_->setText(tr("Δ after"));
    driftName_->setText(tr("after − before"));
    appliedName_->setText(tr("mean applied"));
    checksBox_->setTitle(tr("Tolerance checks"));
    linesBox_->setTitle(tr("Stations and lines"));
    lines_->setHorizontalHeaderLabels({tr("Line"), tr("Station"), tr("Target"), tr("Role")});
    render();
}

void JobDock::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDockWidget::changeEvent(event);
}

void JobDock::showJob(const op::JobView& view) {
    view_ = view;
    render();
}

void JobDock::render() {
    const op::JobView& v = view_;
    title_->setText(v.title);
    settings_->setText(v.settings);
    next_->setText(tr("Next: %1").arg(v.nextStep));
    next_->setStyleSheet(v.complete ? QStringLiteral("color: #2e7d32;") : QString());

    finalLine_->setText(v.final.line.isEmpty() ? tr("No line to orient yet.") : tr("Line %1").arg(v.final.line));
    finalAzimuth_->setText(v.final.azimuth.isEmpty() ? QStringLiteral("—") : v.final.azimuth);
    finalSigma_->setText(v.final.sigma);
    finalBack_->setText(v.final.back);

    runs_->setRowCount(static_cast<int>(v.runs.size()));
    for (int r = 0; r < v.runs.size(); ++r) {
        const op::JobRunRow& run = v.runs[r];
        const QStringList texts = {QString::number(run.id), run.line, run.group, run.measured, run.beta,
                                   run.targetTrue,          run.grid, run.sigma, run.status,   run.flags};
        // Rejected and refused runs are kept but greyed or red; a flagged one is amber.
        const QColor color = run.rejected  ? QColor(0x75, 0x75, 0x75)
                             : run.invalid ? QColor(0xc6, 0x28, 0x28)
                             : run.flagged ? QColor(0xb2, 0x6a, 0x00)
                                           : QColor();
        for (int c = 0; c < ColCount; ++c) {
            QTableWidgetItem* item = cell(texts[c]);
            item->setData(Qt::UserRole, run.id);
            if (color.isValid()) item->setForeground(color);
            if (c == ColStatus || c == ColFlags) item->setToolTip(texts[c]);
            runs_->setItem(r, c, item);
        }
    }
    runs_->resizeColumnsToContents();

    before_->setText(v.constant.before);
    after_->setText(v.constant.after);
    drift_->setText(v.constant.drift);
    applied_->setText(v.constant.applied);

    while (QLayoutItem* item = checksLayout_->takeAt(0)) {
        if (QLayout* l = item->layout()) {
            while (QLayoutItem* inner = l->takeAt(0)) {
                delete inner->widget();
                delete inner;
            }
        }
        delete item->widget();
        delete item;
    }
    if (v.checks.isEmpty()) {
        auto* none = new QLabel(tr("No check yet: it needs two runs or more."), checksBox_);
        none->setWordWrap(true);
        checksLayout_->addWidget(none);
    }
    for (int i = 0; i < v.checks.size(); ++i) {
        const op::JobCheckLight& c = v.checks[i];
        auto* row = new QHBoxLayout;
        auto* light = new QLabel(checksBox_);
        light->setObjectName(QStringLiteral("jobCheckLight%1").arg(i));
        light->setStyleSheet(lightStyle(c.pass ? op::QaLevel::Good : op::QaLevel::Bad));
        light->setToolTip(c.pass ? tr("pass") : tr("fail"));
        auto* text = new QLabel(
            tr("%1, %2: %3 (limit %4) %5").arg(c.title, c.subject, c.figure, c.limit, c.pass ? tr("pass") : tr("fail")),
            checksBox_);
        text->setObjectName(QStringLiteral("jobCheckText%1").arg(i));
        text->setWordWrap(true);
        row->addWidget(light);
        row->addWidget(text, 1);
        checksLayout_->addLayout(row);
    }

    QStringList stations;
    for (const QString& s : v.stations) stations << s.toHtmlEscaped();
    stations_->setText(stations.isEmpty() ? tr("No station yet.") : stations.join(QStringLiteral("<br>")));
    lines_->setRowCount(static_cast<int>(v.lines.size()));
    for (int r = 0; r < v.lines.size(); ++r) {
        const op::JobLineRow& l = v.lines[r];
        lines_->setItem(r, 0, cell(l.name));
        lines_->setItem(r, 1, cell(l.station));
        lines_->setItem(r, 2, cell(l.target));
        lines_->setItem(r, 3, cell(l.role));
    }
    lines_->resizeColumnsToContents();
    notes_->setText(v.notes.join(QLatin1Char('\n')));
    notes_->setVisible(!v.notes.isEmpty());
}

QMenu* JobDock::runMenu(int row) {
    auto* menu = new QMenu(this);
    menu->setObjectName(QStringLiteral("jobRunMenu"));
    if (row < 0 || row >= view_.runs.size()) return menu;
    const op::JobRunRow& run = view_.runs[row];
    const int id = run.id;
    QAction* reject = menu->addAction(tr("Reject run %1…").arg(id), this, [this, id] { askRejectReason(id); });
    reject->setObjectName(QStringLiteral("rejectRun"));
    reject->setEnabled(!run.rejected);
    QAction* accept =
        menu->addAction(tr("Accept run %1 again").arg(id), this, [this, id] { emit decisionRequested(id, false, {}); });
    accept->setObjectName(QStringLiteral("acceptRun"));
    accept->setEnabled(run.rejected);
    return menu;
}

void JobDock::askRejectReason(int id) {
    auto* dialog = new QInputDialog(this);
    dialog->setObjectName(QStringLiteral("rejectReasonDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Reject run %1").arg(id));
    dialog->setLabelText(tr("Why is this run rejected? (required; the report shows it)"));
    connect(dialog, &QInputDialog::textValueSelected, this,
            [this, id](const QString& reason) { emit decisionRequested(id, true, reason.trimmed()); });
    dialog->open();
}

QString JobDock::nextStepText() const { return next_->text(); }

QString JobDock::finalText() const {
    return finalAzimuth_->text() + QLatin1Char(' ') + finalSigma_->text() + QLatin1Char(' ') + finalBack_->text();
}

}  // namespace nf::ui
