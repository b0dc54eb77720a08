// The horizontal angle β from the instrument's reference direction to the target (clockwise),
// and its σ, in any unit: asked when a run of a job ends, before the run is filed.
#pragma once

#include <functional>

#include "ui/job_entry_dialog.h"

namespace nf::ui {

class AngleField;

struct BetaEntry {
    double beta_rad = 0.0;
    double sigma_rad = 0.0;
};

class JobBetaDialog : public JobEntryDialog {
    Q_OBJECT
public:
    /// `apply` files the run with this β: "" or what is wrong (the dialog then stays open).
    using Apply = std::function<QString(const BetaEntry&)>;
    /// `where`: the run's place ("known edge K1-K2 (before): run 2 of 3"); `measured`: T ± σ as text.
    JobBetaDialog(const QString& where, const QString& measured, Apply apply, QWidget* parent = nullptr);

    AngleField* betaField() const { return beta_; }
    AngleField* sigmaField() const { return sigma_; }

protected:
    QString submit() override;

private:
    Apply apply_;
    AngleField* beta_;
    AngleField* sigma_;
};

}  // namespace nf::ui
