#include "survey/gama_xml.h"

#include <cstdio>

#include "core/units.h"

namespace nf::survey {
namespace {

// Names are user text: the five characters XML reserves are escaped (control characters
// never reach here: the job refuses them in names).
std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    return out;
}

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// Gama's sexagesimal form: degrees, minutes and seconds joined by dashes ("57-32-28.428").
// core's DMS text carries the rounding of the seconds correctly; only its signs are replaced.
std::string gamaDms(double rad) {
    std::string dms = units::formatAngle(rad, units::AngleUnit::Dms, 3);  // 57°32'28.428"
    std::string out;
    for (std::size_t i = 0; i < dms.size(); ++i) {
        if (dms.compare(i, 2, "\u00b0") == 0) {
            out += '-';
            ++i;
        } else if (dms[i] == '\'') {
            out += '-';
        } else if (dms[i] != '"') {
            out += dms[i];
        }
    }
    return out;
}

std::string observation(const Line& line, const LineOrientation& o, GamaAngles angles) {
    const bool gon = angles == GamaAngles::Gon;
    // 1 cc = 1e-4 gon; 6 decimals of gon (0.003″) and 3 of the second keep what the survey measured.
    const std::string val = gon ? fixed(units::radToGon(o.grid_rad), 6) : gamaDms(o.grid_rad);
    const std::string stdev =
        gon ? fixed(units::radToGon(o.sigma_rad) * 1e4, 2) : fixed(units::radToArcsec(o.sigma_rad), 2);
    return "      <azimuth from=\"" + escaped(line.station) + "\" to=\"" + escaped(line.target) + "\" val=\"" + val +
           "\" stdev=\"" + stdev + "\" />\n";
}

}  // namespace

std::string gamaLocalXml(const Job& job, const JobReduction& reduction, GamaAngles angles) {
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xml += "<gama-local xmlns=\"http://www.gnu.org/software/gama/gama-local\">\n";
    xml += "  <network axes-xy=\"ne\" angles=\"left-handed\">\n";
    xml += "    <description>Gyro orientation job " + escaped(job.name) + ": grid azimuths of the oriented lines (" +
           (angles == GamaAngles::Gon ? "gon, stdev in cc" : "degrees, stdev in arcseconds") + ")</description>\n";
    xml += "    <points-observations>\n";
    for (const Station& s : job.stations)
        if (s.grid)
            xml += "      <point id=\"" + escaped(s.name) + "\" x=\"" + fixed(s.grid->northing_m, 4) + "\" y=\"" +
                   fixed(s.grid->easting_m, 4) + "\" />\n";
    for (const LineOrientation& o : reduction.orientations)
        if (o.available) xml += observation(*findLine(job, o.line), o, angles);
    xml += "    </points-observations>\n";
    xml += "  </network>\n";
    xml += "</gama-local>\n";
    return xml;
}

}  // namespace nf::survey
