// The result: the azimuth in the operator's unit with its 1 sigma, the compensated /
// uncompensated pair when a calibration is loaded, and the QA traffic lights with tooltips
// that say what is wrong and what to do.
#pragma once

#include <QList>
#include <QWidget>

#include <optional>

#include "app/presentation/quality.h"
#include "app/session/session_controller.h"
#include "core/units.h"

class QLabel;
class QGridLayout;

namespace nf::ui {

class ResultPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultPanel(QWidget* parent = nullptr);

    void setAngleUnit(units::AngleUnit unit);
    units::AngleUnit angleUnit() const { return unit_; }
    void clear();
    /// Whether an instrument (or the simulator) is connected: the hint before a first result.
    void setConnected(bool connected);
    QString statusText() const;
    /// A live estimate while acquiring (shown as provisional).
    void showLive(const FindResult& result);
    /// The final outcome with its QA checks.
    void showOutcome(const session::SessionOutcome& outcome, const QList<op::QaCheck>& checks);

    /// What the labels show (tests, screenshots).
    QString azimuthText() const;
    QString sigmaText() const;
    QString pairText() const;
    QList<op::QaCheck> checks() const { return checks_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void render();
    void retranslate();

    units::AngleUnit unit_ = units::AngleUnit::Degrees;
    bool connected_ = false;
    std::optional<FindResult> live_;
    std::optional<session::SessionOutcome> outcome_;
    QList<op::QaCheck> checks_;
    QLabel* title_;
    QLabel* azimuth_;
    QLabel* sigma_;
    QLabel* pair_;
    QLabel* status_;
    QLabel* qaTitle_;
    QGridLayout* qaGrid_;
    QList<QLabel*> lights_, qaNames_, qaValues_;
};

}  // namespace nf::ui
