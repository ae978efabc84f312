// SPDX-License-Identifier: MIT
// The input keys of the sea and the vessel, each declared once (reading, validation and the key reference).
#include "sea_schema.hpp"

namespace seacable::io::detail {
namespace {

using namespace seacable::model;

TableSchema<WaveSpectrum> spectrum_schema() {
  TableSchema<WaveSpectrum> s(
      "An irregular sea state: a wave spectrum and its directional spreading. Give Hs with exactly one of "
      "tp, tz and t1 (tp only for torsethaugen), or a table.");
  s.choice("kind", &WaveSpectrum::kind,
           {{"jonswap", SpectrumKind::jonswap},
            {"pierson_moskowitz", SpectrumKind::pierson_moskowitz},
            {"torsethaugen", SpectrumKind::torsethaugen},
            {"table", SpectrumKind::table}})
      .doc(
          "Spectrum: JONSWAP (DNV-RP-C205), Pierson-Moskowitz (= Bretschneider, ISSC), two-peak "
          "Torsethaugen, "
          "or a table of S(omega)")
      .example("\"jonswap\"");
  s.key("hs", &WaveSpectrum::hs)
      .unit("m")
      .greater_than(0)
      .at_most(30)
      .default_text("required unless table")
      .doc("Significant wave height Hs = 4 sqrt(m0)")
      .example("2.5");
  s.key("tp", &WaveSpectrum::tp).unit("s").greater_than(0).at_most(40).doc("Peak period").example("9.0");
  s.key("tz", &WaveSpectrum::tz)
      .unit("s")
      .greater_than(0)
      .at_most(30)
      .doc("Mean zero-upcrossing period 2 pi sqrt(m0/m2), instead of tp")
      .example("6.5");
  s.key("t1", &WaveSpectrum::t1)
      .unit("s")
      .greater_than(0)
      .at_most(30)
      .doc("Mean (centroid) period 2 pi m0/m1, instead of tp")
      .example("7.0");
  s.key("gamma", &WaveSpectrum::gamma)
      .unit("-")
      .at_least(1)
      .at_most(10)
      .default_text("DNV rule from Tp/sqrt(Hs)")
      .doc("JONSWAP peak enhancement factor")
      .example("3.3");
  s.key("table", &WaveSpectrum::table)
      .at_least(0)
      .default_text("none")
      .doc("For kind = \"table\": [omega (rad/s), S (m^2 s/rad)] points, omega increasing; S is zero outside")
      .example("[[0.3, 0.0], [0.6, 2.1], [1.0, 0.4], [2.0, 0.0]]");
  s.key("heading_deg", &WaveSpectrum::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Mean direction the waves travel towards, from +x towards +y")
      .example("180");
  s.choice(
       "spreading", &WaveSpectrum::spreading,
       {{"none", SpreadingKind::none}, {"cos_2s", SpreadingKind::cos_2s}, {"cos_n", SpreadingKind::cos_n}})
      .doc("Directional spreading: long-crested, cos^2s(a/2) or cos^n(a) about the mean heading")
      .example("\"cos_2s\"");
  s.key("spreading_exponent", &WaveSpectrum::spreading_exponent)
      .unit("-")
      .greater_than(0)
      .at_most(100)
      .doc("s of cos_2s or n of cos_n; larger is narrower")
      .example("8");
  return s;
}

TableSchema<RegularWave> regular_wave_schema() {
  TableSchema<RegularWave> s(
      "A single regular (Airy) wave, for RAO sweeps and comparisons with frequency-domain "
      "results.");
  s.key("height", &RegularWave::height)
      .unit("m")
      .required()
      .at_least(0)
      .at_most(40)
      .doc("Wave height, crest to trough")
      .example("2.0");
  s.key("period", &RegularWave::period)
      .unit("s")
      .required()
      .greater_than(0)
      .at_most(60)
      .doc("Period")
      .example("8.0");
  s.key("heading_deg", &RegularWave::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Direction the wave travels towards, from +x towards +y")
      .example("180");
  s.key("phase_deg", &RegularWave::phase)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Phase of the elevation at the origin at t = 0: eta = H/2 cos(w t + phase)")
      .example("0");
  return s;
}

TableSchema<WaveRealisation> realisation_schema() {
  TableSchema<WaveRealisation> s(
      "How an irregular sea is cut into wave components, and which random realisation a single run uses.");
  s.key("components", &WaveRealisation::components)
      .at_least(1)
      .at_most(100000)
      .doc("Number of wave components (one random frequency per equal bin of the energetic band)")
      .example("200");
  s.key("omega_min", &WaveRealisation::omega_min)
      .unit("rad/s")
      .greater_than(0)
      .default_text("automatic")
      .doc("Lower end of the band; absent = where 0.1 % of m0 lies below")
      .example("0.3");
  s.key("omega_max", &WaveRealisation::omega_max)
      .unit("rad/s")
      .greater_than(0)
      .default_text("automatic")
      .doc("Upper end of the band; absent = where 0.1 % of m0 lies above")
      .example("3.0");
  s.key("rayleigh_amplitudes", &WaveRealisation::rayleigh_amplitudes)
      .doc("Draw Rayleigh-distributed amplitudes as well as random phases")
      .example("false");
  s.key("seed", &WaveRealisation::seed)
      .at_least(0)
      .doc("Study seed of the counter-based random numbers")
      .example("20261212");
  s.key("realisation", &WaveRealisation::realisation)
      .at_least(0)
      .doc("Realisation index of a single run (a study sets it per run)")
      .example("0");
  s.key("decorrelate_designs", &WaveRealisation::decorrelate_designs)
      .doc("Give each design variant its own seas instead of common random numbers")
      .example("false");
  return s;
}

TableSchema<Vessel> vessel_schema_of() {
  TableSchema<Vessel> s(
      "The vessel that moves one prescribed point: by 6-DOF displacement RAOs in the waves of [sea], or by a "
      "time series file. Ship axes: x forward, y to port, z up (docs/waves-and-vessel.md).");
  s.key("point", &Vessel::point)
      .required()
      .nonempty()
      .doc("Name of the prescribed point it moves (crane tip, A-frame, fairlead)")
      .example("\"crane_tip\"");
  s.key("rao_file", &Vessel::rao_file)
      .default_text("none")
      .doc("CSV of displacement RAOs, relative to the model file; exclusive with motion_file")
      .example("\"data/generic_ocv_rao.csv\"");
  s.key("motion_file", &Vessel::motion_file)
      .default_text("none")
      .doc("CSV time series t, dx, dy, dz of the point's displacement from its position")
      .example("\"crane_tip_motion.csv\"");
  s.key("position", &Vessel::position)
      .unit("m")
      .doc("RAO reference point of the ship, global axes (z normally 0: the waterline)")
      .example("[0, 0, 0]");
  s.key("heading_deg", &Vessel::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Direction the bow points to, from +x towards +y")
      .example("180");
  s.key("point_offset", &Vessel::point_offset)
      .unit("m")
      .doc("The point relative to the RAO reference point, ship axes")
      .example("[-35, 8, 25]");
  s.choice("rao_phase", &Vessel::rao_phase, {{"lead", RaoPhase::lead}, {"lag", RaoPhase::lag}})
      .doc("Phases in the RAO file: lead x = A cos(w t + p) (WAMIT style), or lag x = A cos(w t - p)")
      .example("\"lag\"");
  s.choice("rao_heading", &Vessel::rao_heading,
           {{"towards", RaoHeading::towards}, {"from", RaoHeading::from}})
      .doc("Headings in the RAO file: direction the waves travel towards, or come from")
      .example("\"towards\"");
  s.choice("rao_rotation_unit", &Vessel::rao_rotation_unit,
           {{"deg", RaoRotationUnit::degrees}, {"rad", RaoRotationUnit::radians}})
      .doc("Unit of the rotation amplitudes in the RAO file, per metre of wave amplitude")
      .example("\"deg\"");
  return s;
}

struct SeaSchemas {
  TableSchema<WaveSpectrum> spectrum = spectrum_schema();
  TableSchema<RegularWave> regular = regular_wave_schema();
  TableSchema<WaveRealisation> realisation = realisation_schema();
  TableSchema<Vessel> vessel = vessel_schema_of();
  TableSchema<Sea> sea{
      "The waves: an irregular sea state or a regular wave (neither: still water), and how the "
      "wave kinematics are evaluated."};

  SeaSchemas() {
    sea.choice("stretching", &Sea::stretching,
               {{"wheeler", WaveStretching::wheeler}, {"vertical", WaveStretching::vertical}})
        .doc(
            "Kinematics above the mean level: Wheeler stretching, or the z = 0 values held up to the surface")
        .example("\"wheeler\"");
    sea.key("infinite_depth", &Sea::infinite_depth)
        .doc("Deep-water wave kinematics whatever the water depth")
        .example("false");
    sea.key("kinematics_tolerance", &Sea::kinematics_tolerance)
        .at_least(0)
        .at_most(0.1)
        .doc(
            "Relative RMS error allowed in the water acceleration at the nodes from sampling the wave "
            "kinematics in time and interpolating between samples; 0 evaluates them at every node and step, "
            "otherwise at least 1e-5")
        .example("1e-3");
    sea.optional_table("spectrum", &Sea::spectrum, spectrum);
    sea.optional_table("regular_wave", &Sea::regular_wave, regular);
    sea.table("realisation", &Sea::realisation, realisation, false);
  }
};

const SeaSchemas& schemas() {
  static const SeaSchemas s;
  return s;
}

}  // namespace

const TableSchema<model::Sea>& sea_schema() {
  return schemas().sea;
}

const TableSchema<model::Vessel>& vessel_schema() {
  return schemas().vessel;
}

}  // namespace seacable::io::detail
