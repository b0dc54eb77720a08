#include "ui/result_panel.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "app/presentation/angle_text.h"
#include "ui/qa_light.h"

namespace nf::ui {
namespace {

// Two columns of lights, so that ten checks take no more height than five did.
constexpr int kCheckColumns = 2;

}  // namespace

ResultPanel::ResultPanel(QWidget* parent) : QWidget(parent) {
    auto* box = new QVBoxLayout(this);
    title_ = new QLabel(this);
    azimuth_ = new QLabel(this);
    azimuth_->setObjectName(QStringLiteral("azimuth"));
    QFont big = azimuth_->font();
    big.setPointSizeF(big.pointSizeF() * 2.4);
    big.setBold(true);
    azimuth_->setFont(big);
    azimuth_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sigma_ = new QLabel(this);
    sigma_->setObjectName(QStringLiteral("sigma"));
    QFont mid = sigma_->font();
    mid.setPointSizeF(mid.pointSizeF() * 1.3);
    sigma_->setFont(mid);
    pair_ = new QLabel(this);
    pair_->setObjectName(QStringLiteral("pair"));
    pair_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("resultStatus"));
    status_->setWordWrap(true);
    box->addWidget(title_);
    box->addWidget(azimuth_);
    box->addWidget(sigma_);
    box->addWidget(pair_);
    box->addWidget(status_);
    qaTitle_ = new QLabel(this);
    box->addWidget(qaTitle_);
    qaGrid_ = new QGridLayout;
    // One light per check of the list every result fills (app/presentation/quality).
    const int checks = static_cast<int>(op::blankQualityChecks().size());
    const int checkRows = (checks + kCheckColumns - 1) / kCheckColumns;
    for (int i = 0; i < checks; ++i) {
        auto* light = new QLabel(this);
        light->setObjectName(QStringLiteral("qaLight%1").arg(i));
        auto* name = new QLabel(this);
        name->setObjectName(QStringLiteral("qaName%1").arg(i));
        auto* value = new QLabel(this);
        const int row = i % checkRows, column = 3 * (i / checkRows);
        qaGrid_->addWidget(light, row, column);
        qaGrid_->addWidget(name, row, column + 1);
        qaGrid_->addWidget(value, row, column + 2);
        lights_ << light;
        qaNames_ << name;
        qaValues_ << value;
    }
    qaGrid_->setColumnStretch(2, 1);
    qaGrid_->setColumnStretch(5, 1);
    box->addLayout(qaGrid_);
    box->addStretch(1);
    retranslate();
}

void ResultPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void ResultPanel::retranslate() {
    title_->setText(tr("Azimuth of the reference direction (true north = 0)"));
    qaTitle_->setText(tr("Quality checks"));
    render();
}

void ResultPanel::setAngleUnit(units::AngleUnit unit) {
    unit_ = unit;
    render();
}

void ResultPanel::setConnected(bool connected) {
    if (connected == connected_) return;
    connected_ = connected;
    render();
}

QString ResultPanel::statusText() const { return status_->text(); }

void ResultPanel::clear() {
    live_.reset();
    outcome_.reset();
    checks_.clear();
    render();
}

void ResultPanel::showLive(const FindResult& result) {
    live_ = result;
    outcome_.reset();
    checks_.clear();
    render();
}

void ResultPanel::showOutcome(const session::SessionOutcome& outcome, const QList<op::QaCheck>& checks) {
    outcome_ = outcome;
    live_.reset();
    checks_ = checks;
    render();
}

void ResultPanel::render() {
    const FindResult* r = outcome_ ? &outcome_->result : live_ ? &*live_ : nullptr;
    // A session that did not end Done shows what its data gave, marked as such.
    const bool partial = outcome_ && outcome_->state != session::SessionState::Done;
    azimuth_->setStyleSheet(partial || (live_ && !outcome_) ? QStringLiteral("color: #757575;") : QString());
    if (r && r->valid) {
        azimuth_->setText(op::azimuthText(r->azimuth_rad, unit_));
        sigma_->setText(
            partial
                ? tr("± %1 (1σ) — incomplete session, not a valid result").arg(op::smallAngleText(r->sigma_rad, unit_))
                : tr("± %1 (1σ)").arg(op::smallAngleText(r->sigma_rad, unit_)));
    } else {
        azimuth_->setText(QStringLiteral("—"));
        sigma_->setText(QString());
    }
    pair_->clear();
    if (outcome_ && outcome_->alternate && outcome_->alternate->valid && outcome_->result.valid) {
        const FindResult& comp = outcome_->compensated ? outcome_->result : *outcome_->alternate;
        const FindResult& unc = outcome_->compensated ? *outcome_->alternate : outcome_->result;
        pair_->setText(tr("Compensated: %1 ± %2\nUncompensated: %3 ± %4")
                           .arg(op::azimuthText(comp.azimuth_rad, unit_), op::smallAngleText(comp.sigma_rad, unit_),
                                op::azimuthText(unc.azimuth_rad, unit_), op::smallAngleText(unc.sigma_rad, unit_)));
    }
    if (outcome_) {
        const QString state = session::stateName(outcome_->state);
        if (outcome_->state == session::SessionState::Done)
            status_->setText(tr("Done: %1 turns, %2 s acquired%3")
                                 .arg(outcome_->result.turns, 0, 'f', 1)
                                 .arg(outcome_->acquired_s, 0, 'f', 0)
                                 .arg(outcome_->compensated ? tr(", compensated") : QString()));
        else status_->setText(tr("%1: %2").arg(state, outcome_->reason));
        // A result the quality gate refused, or a failed session, is red: not to be used.
        status_->setStyleSheet(outcome_->state == session::SessionState::Failed ? QStringLiteral("color: #c62828;")
                                                                                : QString());
    } else if (live_) {
        status_->setStyleSheet(QString());
        status_->setText(tr("Provisional (still acquiring): %1 turns so far").arg(live_->turns, 0, 'f', 1));
    } else {
        status_->setStyleSheet(QString());
        status_->setText(connected_ ? tr("No result yet: press Find North.")
                                    : tr("No result yet: connect the instrument and press Find North."));
    }
    const QList<op::QaCheck> blank = op::blankQualityChecks();  // not static: the language may change
    for (int i = 0; i < lights_.size(); ++i) {
        const bool have = i < checks_.size();
        const op::QaCheck c = have ? checks_[i] : i < blank.size() ? blank[i] : op::QaCheck{};
        lights_[i]->setStyleSheet(lightStyle(have ? c.level : op::QaLevel::Unknown));
        qaNames_[i]->setText(c.title);
        qaValues_[i]->setText(have ? c.value : QString());
        const QString tip = have ? c.advice : tr("Shown when the session ends.");
        for (QLabel* l : {lights_[i], qaNames_[i], qaValues_[i]}) l->setToolTip(tip);
    }
}

QString ResultPanel::azimuthText() const { return azimuth_->text(); }
QString ResultPanel::sigmaText() const { return sigma_->text(); }
QString ResultPanel::pairText() const { return pair_->text(); }

}  // namespace nf::ui
