// The oriented lines as azimuth observations in GNU Gama's XML input for gama-local:
//
//   <gama-local xmlns="http://www.gnu.org/software/gama/gama-local">
//     <network axes-xy="ne" angles="left-handed">        (x north, y east, angles clockwise)
//       <description>...</description>
//       <points-observations>
//         <point id="K1" x="northing" y="easting"/>       (stations with grid coordinates)
//         <azimuth from="P1" to="P2" val="..." stdev="..."/>
//
// Gama's angles are gon with the standard deviation in cc (centicentigon, 1 cc = 0.324″), or
// sexagesimal "ddd-mm-ss.sss" with the standard deviation in arcseconds.
#pragma once

#include <string>

#include "survey/job.h"
#include "survey/reduction.h"

namespace nf::survey {

enum class GamaAngles { Gon, Dms };

/// The document, with one <azimuth> per oriented edge whose grid azimuth is available.
std::string gamaLocalXml(const Job& job, const JobReduction& reduction, GamaAngles angles);

}  // namespace nf::survey
