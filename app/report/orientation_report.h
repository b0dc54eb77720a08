// The orientation report as a PDF (the "gyro orientation results table"), in the UI language:
// the job, stations and instrument; every run (time, duration, T, σ, QA, β, A_t, α_t, decision
// and flags); the known edge (α₀, γ₀, Δ before and after, their difference, the mean applied);
// each oriented line (T, β, A_t, γ, α_t ± σ, back azimuth); the tolerance checks (figure,
// limit, pass/fail) and the units. Azimuths are in the project's unit, σ in arcseconds.
// Its CSV, JSON and GNU Gama forms are survey/report_data and survey/gama_xml.
#pragma once

#include <QString>

#include "survey/gama_xml.h"
#include "survey/job.h"
#include "survey/reduction.h"

namespace nf::report {

/// The report as HTML (what the PDF prints; tests read its text).
QString orientationReportHtml(const survey::Job& job, const survey::JobReduction& reduction);

/// The PDF. Needs a QGuiApplication (offscreen is fine). "" or an error naming the file.
[[nodiscard]] QString writeOrientationPdf(const QString& path, const survey::Job& job,
                                          const survey::JobReduction& reduction);

/// The deliverables of a job, one home for the CLI and the GUI.
enum class OrientationFormat { Pdf, Csv, Json, GamaXml };

/// Write one deliverable to `path`: the PDF above, the CSV and JSON of survey/report_data, the
/// GNU Gama XML of survey/gama_xml with its angles in `gamaAngles`. Written atomically (an older
/// file of that name stays as it was on failure). "" or an error naming the file.
[[nodiscard]] QString writeOrientationDeliverable(OrientationFormat format, const QString& path, const survey::Job& job,
                                                  const survey::JobReduction& reduction,
                                                  survey::GamaAngles gamaAngles = survey::GamaAngles::Gon);

}  // namespace nf::report
