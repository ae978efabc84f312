// SPDX-License-Identifier: MIT
// The input keys of a model file, each declared once: reading, validation and docs/input-format.md all
// come from here.
#include "model_schema.hpp"

#include "sea_schema.hpp"

namespace seacable::io::detail {
namespace {

using namespace seacable::model;

TableSchema<Seabed> seabed_schema() {
  TableSchema<Seabed> s("Seabed contact (penalty spring-damper per unit length) and Coulomb friction.");
  s.key("stiffness", &Seabed::stiffness)
      .unit("N/m/m")
      .greater_than(0)
      .doc("Normal reaction per metre of line per metre of penetration")
      .example("1.0e5");
  s.key("damping_ratio", &Seabed::damping_ratio)
      .unit("-")
      .at_least(0)
      .at_most(2)
      .doc("Fraction of critical damping of a node on its seabed spring")
      .example("0.5");
  s.key("slope_deg", &Seabed::slope)
      .degrees()
      .at_least(0)
      .below(45)
      .doc("Inclination of the seabed plane")
      .example("2.0");
  s.key("slope_heading_deg", &Seabed::slope_heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Direction, from +x towards +y, in which the seabed deepens")
      .example("90");
  s.key("friction_axial", &Seabed::friction_axial)
      .unit("-")
      .at_least(0)
      .at_most(5)
      .doc("Coulomb friction coefficient along the line")
      .example("0.5");
  s.key("friction_lateral", &Seabed::friction_lateral)
      .unit("-")
      .at_least(0)
      .at_most(5)
      .doc("Coulomb friction coefficient across the line")
      .example("1.0");
  s.key("friction_velocity", &Seabed::friction_velocity)
      .unit("m/s")
      .greater_than(0)
      .doc("Slip speed at which friction reaches its full value (regularised Coulomb)")
      .example("0.01");
  return s;
}

TableSchema<Current> current_schema() {
  TableSchema<Current> s("Steady current: a speed profile over depth and one direction.");
  s.choice("profile", &Current::profile,
           {{"uniform", CurrentProfile::uniform},
            {"power_law", CurrentProfile::power_law},
            {"table", CurrentProfile::table}})
      .doc("Shape of the speed profile over depth")
      .example("\"power_law\"");
  s.key("surface_speed", &Current::surface_speed)
      .unit("m/s")
      .at_least(0)
      .at_most(10)
      .doc("Speed at the mean water level (uniform and power_law profiles)")
      .example("0.8");
  s.key("heading_deg", &Current::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Direction the current flows towards, from +x towards +y")
      .example("45");
  s.key("exponent", &Current::exponent)
      .unit("-")
      .greater_than(0)
      .at_most(1)
      .doc("Power-law exponent: u(z) = surface_speed ((depth + z) / depth)^exponent")
      .example("0.142857");
  s.key("depths", &Current::depths)
      .unit("m")
      .at_least(0)
      .doc("Depths below the mean level of the table profile, increasing")
      .example("[0, 50, 300]");
  s.key("speeds", &Current::speeds)
      .unit("m/s")
      .at_least(0)
      .at_most(10)
      .doc("Speeds at `depths` (table profile)")
      .example("[1.0, 0.6, 0.1]");
  return s;
}

TableSchema<LineType> line_type_schema() {
  TableSchema<LineType> s("Cable, wire rope, chain or umbilical properties, per unit length.");
  s.key("name", &LineType::name).required().nonempty().doc("Name that lines refer to").example("\"wire\"");
  s.key("diameter", &LineType::diameter)
      .unit("m")
      .required()
      .greater_than(0)
      .doc("Hydrodynamic and volumetric diameter")
      .example("0.047");
  s.key("mass_per_length", &LineType::mass_per_length)
      .unit("kg/m")
      .required()
      .greater_than(0)
      .doc("Mass in air per unstretched metre")
      .example("7.2");
  s.key("ea", &LineType::ea)
      .unit("N")
      .greater_than(0)
      .default_text("required unless tension_strain")
      .doc("Axial stiffness of a linear line")
      .example("1.57e7");
  s.key("tension_strain", &LineType::tension_strain)
      .at_least(0)
      .default_text("none")
      .doc("Nonlinear axial stiffness as [strain, tension (N)] points from [0, 0], instead of ea")
      .example("[[0, 0], [0.01, 2.0e5], [0.03, 1.0e6]]");
  s.key("mbl", &LineType::mbl)
      .unit("N")
      .required()
      .greater_than(0)
      .doc("Minimum breaking load; with the stiffness it gives the breaking strain")
      .example("1.9e6");
  s.key("axial_damping", &LineType::axial_damping)
      .unit("N s")
      .at_least(0)
      .doc("Axial damping: tension per unit strain rate")
      .example("1.0e5");
  s.key("axial_damping_ratio", &LineType::axial_damping_ratio)
      .unit("-")
      .at_least(0)
      .at_most(2)
      .default_text("none")
      .doc("Axial damping as a fraction of the critical damping of a segment, instead of axial_damping")
      .example("0.8");
  s.key("ei", &LineType::ei)
      .unit("N m^2")
      .at_least(0)
      .doc("Bending stiffness; 0 for wire rope")
      .example("2.0e3");
  s.key("cd_normal", &LineType::cd_normal)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Drag coefficient on the diameter for flow normal to the line")
      .example("1.2");
  s.key("cd_tangential", &LineType::cd_tangential)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Drag coefficient on the diameter for flow along the line")
      .example("0.008");
  s.key("ca_normal", &LineType::ca_normal)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Added-mass coefficient for normal acceleration")
      .example("1.0");
  s.key("ca_tangential", &LineType::ca_tangential)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Added-mass coefficient for axial acceleration")
      .example("0.0");
  return s;
}

TableSchema<RegularMotion> motion_schema() {
  TableSchema<RegularMotion> s(
      "Regular harmonic motion of a prescribed point about its initial position: "
      "x_k(t) = amplitude_k sin(2 pi t / period + phase_k).");
  s.key("amplitude", &RegularMotion::amplitude)
      .unit("m")
      .at_least(0)
      .at_most(50)
      .doc("Amplitude per axis")
      .example("[0, 0, 1.5]");
  s.key("period", &RegularMotion::period)
      .unit("s")
      .greater_than(0)
      .at_most(1000)
      .doc("Period of the motion")
      .example("8.0");
  s.key("phase_deg", &RegularMotion::phase)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Phase per axis")
      .example("[90, 0, 0]");
  return s;
}

TableSchema<Point> point_schema(const TableSchema<RegularMotion>& motion) {
  TableSchema<Point> s(
      "Line ends and joints: fixed (anchor), prescribed (crane tip, fairlead) or free lumped "
      "bodies (payload, ROV, clump weight).");
  s.key("name", &Point::name).required().nonempty().doc("Name that lines refer to").example("\"crane_tip\"");
  s.choice("kind", &Point::kind,
           {{"fixed", PointKind::fixed}, {"prescribed", PointKind::prescribed}, {"free", PointKind::free}})
      .required()
      .doc("How the point moves")
      .example("\"free\"");
  s.key("position", &Point::position)
      .unit("m")
      .required()
      .doc("Initial position; z up from the mean water level")
      .example("[0, 0, -150]");
  s.key("mass", &Point::mass)
      .unit("kg")
      .greater_than(0)
      .default_text("required for free points")
      .doc("Mass in air of a free body")
      .example("25000");
  s.key("volume", &Point::volume)
      .unit("m^3")
      .at_least(0)
      .doc("Displaced volume of a free body")
      .example("8.5");
  s.key("added_mass", &Point::added_mass)
      .unit("kg")
      .at_least(0)
      .doc("Added mass per global axis of a free body")
      .example("[12000, 12000, 30000]");
  s.key("drag_area", &Point::drag_area)
      .unit("m^2")
      .at_least(0)
      .doc("Projected area per global axis of a free body")
      .example("[12, 12, 16]");
  s.key("cd", &Point::cd)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Drag coefficient per global axis of a free body")
      .example("[1.0, 1.0, 2.0]");
  s.optional_table("motion", &Point::motion, motion);
  return s;
}

TableSchema<Payout> payout_schema() {
  TableSchema<Payout> s(
      "Winch payout (speed > 0) or haul-in (speed < 0) at end B: the line's unstretched length changes in "
      "time; "
      "nodes are inserted (or merged) at end B to keep segments near their nominal length.");
  s.key("speed", &Payout::speed)
      .unit("m/s")
      .at_least(-10)
      .at_most(10)
      .doc("Constant winch speed, when no speed_history is given")
      .example("1.0");
  s.key("speed_history", &Payout::speed_history)
      .default_text("none")
      .doc("Speed against time as [time (s), speed (m/s)] points, linear between them, held after the last")
      .example("[[0, 0], [10, 1.0], [400, 1.0], [410, 0]]");
  s.key("start_time", &Payout::start_time).unit("s").at_least(0).doc("When the winch starts").example("20");
  s.key("final_length", &Payout::final_length)
      .unit("m")
      .greater_than(0)
      .default_text("none")
      .doc("Length at which the winch stops")
      .example("500");
  s.key("speed_scale", &Payout::speed_scale)
      .unit("-")
      .greater_than(0)
      .at_most(10)
      .doc("Factor on speed and speed_history: one drum's law on a line wound at another radius")
      .example("1.035");
  return s;
}

TableSchema<HeaveController> controller_schema() {
  TableSchema<HeaveController> s(
      "Active heave compensation through the winch (control = \"active\"): the law's commanded payout from "
      "the payload's heave (and the crane tip's, fed forward), followed by the winch as a first-order lag "
      "after a delay (docs/winch-and-compensation.md).");
  s.choice("law", &HeaveController::law, {{"pid", ControlLaw::pid}, {"lqr", ControlLaw::lqr}})
      .doc("PID on the payload heave, or LQR on the fitted model a z'' + b z' + z = z_tip - payout")
      .example("\"lqr\"");
  s.key("kp", &HeaveController::kp).unit("m/m").doc("PID: payout per metre of payload heave").example("2.0");
  s.key("ki", &HeaveController::ki).unit("1/s").doc("PID: payout per metre second of heave").example("0.1");
  s.key("kd", &HeaveController::kd).unit("s").doc("PID: payout per m/s of heave velocity").example("1.0");
  s.key("feed_forward", &HeaveController::feed_forward)
      .unit("-")
      .at_least(0)
      .at_most(1)
      .doc("Share of the crane tip's measured heave (and its rate) fed forward to the payout")
      .example("1.0");
  s.key("bandwidth", &HeaveController::bandwidth)
      .unit("rad/s")
      .greater_than(0)
      .doc("K of the winch lag u' = K (u0 - u): how fast the payout follows the command")
      .example("5");
  s.key("delay", &HeaveController::delay)
      .unit("s")
      .at_least(0)
      .at_most(10)
      .doc("Sensor and actuator delay of the command (rounded up to whole steps)")
      .example("0.2");
  s.key("max_acceleration", &HeaveController::max_acceleration)
      .unit("m/s^2")
      .greater_than(0)
      .default_text("none")
      .doc("Limit of the commanded line acceleration")
      .example("2.0");
  s.key("model_a", &HeaveController::model_a)
      .unit("s^2")
      .greater_than(0)
      .default_text("required for lqr")
      .doc("LQR model's a: about (M + Ma + mL/3) / (EA/L), the squared reciprocal of the natural frequency")
      .example("7.34");
  s.key("model_b", &HeaveController::model_b)
      .unit("s")
      .at_least(0)
      .default_text("required for lqr")
      .doc("LQR model's b: 2 zeta sqrt(a)")
      .example("0.19");
  s.key("q_heave", &HeaveController::q_heave)
      .unit("1/(m^2 s)")
      .at_least(0)
      .doc("LQR weight of the payload heave")
      .example("1.0");
  s.key("q_velocity", &HeaveController::q_velocity)
      .unit("s/m^2")
      .at_least(0)
      .doc("LQR weight of the heave velocity")
      .example("0.0");
  s.key("q_payout", &HeaveController::q_payout)
      .unit("1/(m^2 s)")
      .at_least(0)
      .doc("LQR weight of the payout")
      .example("0.0");
  s.key("r", &HeaveController::r)
      .unit("1/(m^2 s)")
      .greater_than(0)
      .doc("LQR weight of the commanded payout (control effort)")
      .example("1.0e-3");
  return s;
}

TableSchema<Winch> winch_schema(const TableSchema<HeaveController>& controller) {
  TableSchema<Winch> s(
      "A drum winch at end B, instead of a prescribed payout: the line tension loads the drum, the drum's "
      "rotation pays out (or hauls in) the line; drum, gearbox, motor, brake and the drive's control "
      "(docs/winch-and-compensation.md).");
  s.key("drum_radius", &Winch::drum_radius)
      .unit("m")
      .required()
      .greater_than(0)
      .doc("Radius of the wire's centre on the empty drum (core plus half the wire diameter)")
      .example("0.68");
  s.key("drum_width", &Winch::drum_width)
      .unit("m")
      .at_least(0)
      .doc("Width between the flanges; > 0 makes the radius grow with the spooled wire, 0 keeps it constant")
      .example("1.2");
  s.key("spooled_length", &Winch::spooled_length)
      .unit("m")
      .at_least(0)
      .doc("Wire on the drum at the start, besides the line's length (sets the radius with drum_width)")
      .example("1500");
  s.key("drum_inertia", &Winch::drum_inertia)
      .unit("kg m^2")
      .required()
      .greater_than(0)
      .doc("Rotational inertia of the drum and its shaft (with the spooled wire)")
      .example("1600");
  s.key("motor_inertia", &Winch::motor_inertia)
      .unit("kg m^2")
      .at_least(0)
      .doc("Rotor inertia of the motor, reflected to the drum by gear_ratio^2")
      .example("0.1");
  s.key("gear_ratio", &Winch::gear_ratio)
      .unit("-")
      .greater_than(0)
      .doc("Motor turns per drum turn")
      .example("141");
  s.key("efficiency", &Winch::efficiency)
      .unit("-")
      .greater_than(0)
      .at_most(1)
      .doc("Gearbox efficiency: drum torque = efficiency gear_ratio motor torque")
      .example("0.925");
  s.key("max_torque", &Winch::max_torque)
      .unit("N m")
      .required()
      .greater_than(0)
      .doc("Motor torque limit, either way")
      .example("10000");
  s.key("max_speed", &Winch::max_speed)
      .unit("rad/s")
      .required()
      .greater_than(0)
      .doc("Motor speed limit, either way")
      .example("157");
  s.key("max_power", &Winch::max_power)
      .unit("W")
      .greater_than(0)
      .default_text("none")
      .doc("Motor power limit, driving or braking")
      .example("5.0e5");
  s.key("brake_torque", &Winch::brake_torque)
      .unit("N m")
      .at_least(0)
      .doc("Holding brake at the drum, applied when the drive stops; 0 = the motor holds the drum")
      .example("2.0e5");
  s.key("speed_loop_bandwidth", &Winch::speed_loop_bandwidth)
      .unit("rad/s")
      .greater_than(0)
      .doc("Bandwidth of the drive's speed loop (speed and length control)")
      .example("5");
  s.choice("control", &Winch::control,
           {{"speed", WinchControl::speed},
            {"length", WinchControl::length},
            {"tension", WinchControl::tension},
            {"active", WinchControl::active}})
      .doc(
          "What the drive follows: a payout speed profile, a target length, a constant tension, or the "
          "active heave compensation of [lines.winch.controller]")
      .example("\"tension\"");
  s.key("speed", &Winch::speed)
      .unit("m/s")
      .at_least(-10)
      .at_most(10)
      .doc("Line speed of the profile (speed control, > 0 pays out); largest approach speed (length control)")
      .example("1.0");
  s.key("acceleration", &Winch::acceleration)
      .unit("m/s^2")
      .greater_than(0)
      .doc("Acceleration and deceleration of the trapezoidal speed profile")
      .example("0.2");
  s.key("start_time", &Winch::start_time)
      .unit("s")
      .at_least(0)
      .doc("When the drive starts the profile (held before)")
      .example("20");
  s.key("final_length", &Winch::final_length)
      .unit("m")
      .greater_than(0)
      .default_text("none")
      .doc("Speed control: length at which the drum comes to rest, decelerating to it")
      .example("500");
  s.key("target_length", &Winch::target_length)
      .unit("m")
      .greater_than(0)
      .default_text("required for length control")
      .doc("Length control: the length to reach and hold")
      .example("300");
  s.key("tension", &Winch::tension)
      .unit("N")
      .greater_than(0)
      .default_text("required for tension control")
      .doc("Tension control: set tension at end B")
      .example("1.2e5");
  s.key("tension_deadband", &Winch::tension_deadband)
      .unit("N")
      .at_least(0)
      .doc("Tension control: the drum is held while the tension is within this of the set tension")
      .example("5000");
  s.optional_table("controller", &Winch::controller, controller);
  return s;
}

TableSchema<Compensator> compensator_schema() {
  TableSchema<Compensator> s(
      "A passive heave compensator at end B of a line: a cylinder on a gas accumulator carrying the line "
      "below the crane tip; the stroke (compressing the gas) lengthens the line between tip and load "
      "(docs/winch-and-compensation.md).");
  s.key("line", &Compensator::line)
      .required()
      .nonempty()
      .doc(
          "Name of the line it carries at end B; the line may also have a [lines.winch] (passive plus "
          "active: the stroke and the winch's payout add), not a [lines.payout]")
      .example("\"lift_wire\"");
  s.key("piston_area", &Compensator::piston_area)
      .unit("m^2")
      .required()
      .greater_than(0)
      .doc("Area of the piston the gas pressure acts on")
      .example("0.05");
  s.key("accumulator_volume", &Compensator::accumulator_volume)
      .unit("m^3")
      .required()
      .greater_than(0)
      .doc("Gas volume with the rod fully out (stroke 0)")
      .example("0.5");
  s.key("precharge_pressure", &Compensator::precharge_pressure)
      .unit("Pa")
      .required()
      .greater_than(0)
      .doc("Gas pressure with the rod fully out (stroke 0)")
      .example("1.5e6");
  s.key("polytropic_exponent", &Compensator::polytropic_exponent)
      .unit("-")
      .at_least(1)
      .at_most(1.67)
      .doc("n of p V^n = constant: 1 isothermal, 1.4 adiabatic nitrogen")
      .example("1.3");
  s.key("stroke", &Compensator::stroke)
      .unit("m")
      .required()
      .greater_than(0)
      .doc("Usable stroke between the end stops")
      .example("3.0");
  s.key("piston_mass", &Compensator::piston_mass)
      .unit("kg")
      .greater_than(0)
      .doc("Mass moving with the piston: piston, rod, sheave")
      .example("500");
  s.key("damping", &Compensator::damping)
      .unit("N s/m")
      .at_least(0)
      .doc("Viscous damping of the stroke (orifice, linearised)")
      .example("5000");
  s.key("friction", &Compensator::friction)
      .unit("N")
      .at_least(0)
      .doc("Coulomb friction of the seals")
      .example("2000");
  s.key("end_stop_stiffness", &Compensator::end_stop_stiffness)
      .unit("N/m")
      .greater_than(0)
      .doc("Contact stiffness of either end stop")
      .example("1.0e7");
  return s;
}

TableSchema<Line> line_schema(const TableSchema<Payout>& payout, const TableSchema<Winch>& winch) {
  TableSchema<Line> s("A line from point end_a (arc length 0) to point end_b.");
  s.key("name", &Line::name).required().nonempty().doc("Name that buoys refer to").example("\"lift_wire\"");
  s.key("line_type", &Line::line_type)
      .required()
      .nonempty()
      .doc("Name of a [[line_types]] entry")
      .example("\"wire\"");
  s.key("end_a", &Line::end_a)
      .required()
      .nonempty()
      .doc("Name of the point at end A, or \"body.connection\" of a body's connection")
      .example("\"payload\"");
  s.key("end_b", &Line::end_b)
      .required()
      .nonempty()
      .doc("Name of the point at end B, or \"body.connection\"")
      .example("\"crane_tip\"");
  s.key("length", &Line::length)
      .unit("m")
      .required()
      .greater_than(0)
      .doc("Unstretched length")
      .example("150");
  s.key("segments", &Line::segments)
      .required()
      .at_least(1)
      .at_most(100000)
      .doc("Number of segments (nodes = segments + 1)")
      .example("50");
  s.key("drum", &Line::drum)
      .nonempty()
      .doc(
          "Name of the line whose [lines.winch] drum also spools this line at end B (instead of a payout "
          "or winch of its own): the drum turns under the sum of its lines' end-B tensions and pays each "
          "out by its rotation, as seed 004's drum 1 carries cables 1 and 3 (docs/winch-and-compensation.md)")
      .example("\"cable_1\"");
  s.optional_table("payout", &Line::payout, payout);
  s.optional_table("winch", &Line::winch, winch);
  return s;
}

TableSchema<Buoy> buoy_schema() {
  TableSchema<Buoy> s("A submerged buoy or clump weight clamped on a line at an arc length from end A.");
  s.key("name", &Buoy::name).required().nonempty().example("\"buoy_1\"");
  s.key("line", &Buoy::line).required().nonempty().doc("Name of the line it sits on").example("\"mooring\"");
  s.key("arc_length", &Buoy::arc_length)
      .unit("m")
      .required()
      .greater_than(0)
      .doc("Unstretched arc length from end A, less than the line's length")
      .example("2100");
  s.key("mass", &Buoy::mass).unit("kg").required().greater_than(0).doc("Mass in air").example("29651");
  s.key("volume", &Buoy::volume).unit("m^3").required().at_least(0).doc("Displaced volume").example("143.8");
  s.key("added_mass", &Buoy::added_mass).unit("kg").at_least(0).doc("Isotropic added mass").example("73694");
  s.key("drag_area", &Buoy::drag_area).unit("m^2").at_least(0).doc("Projected area").example("33.2");
  s.key("cd", &Buoy::cd)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Drag coefficient on drag_area")
      .example("0.5");
  return s;
}

TableSchema<Connection> connection_schema() {
  TableSchema<Connection> s(
      "A point fixed in a body that lines attach to: end_a or end_b = \"body.connection\".");
  s.key("name", &Connection::name)
      .required()
      .nonempty()
      .doc("Name after the body's and a dot")
      .example("\"corner_1\"");
  s.key("position", &Connection::position)
      .unit("m")
      .required()
      .doc("Position in body axes from the body origin")
      .example("[1.5, 1.5, 0.5]");
  return s;
}

TableSchema<Body> body_schema(const TableSchema<RegularMotion>& motion,
                              const TableSchema<Connection>& connection) {
  TableSchema<Body> s(
      "A rigid body in six degrees of freedom (docs/bodies.md): fixed, prescribed (its origin follows "
      "[bodies.motion]) or free (Newton-Euler in body axes). Orientation R = Rz(yaw) Ry(pitch) Rx(roll), "
      "body to "
      "global; body-axis positions are from the body origin.");
  s.key("name", &Body::name)
      .required()
      .nonempty()
      .doc("Name that line ends refer to, before the dot")
      .example("\"platform\"");
  s.choice("kind", &Body::kind,
           {{"fixed", BodyKind::fixed}, {"prescribed", BodyKind::prescribed}, {"free", BodyKind::free}})
      .doc("How the body moves")
      .example("\"free\"");
  s.key("position", &Body::position)
      .unit("m")
      .required()
      .doc("Initial global position of the body origin; z up from the mean water level")
      .example("[0, 0, -7.2]");
  s.key("orientation_deg", &Body::orientation)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .doc("Initial roll, pitch and yaw about x, y and z, applied as Rz(yaw) Ry(pitch) Rx(roll)")
      .example("[0, 5, 0]");
  s.key("mass", &Body::mass)
      .unit("kg")
      .greater_than(0)
      .default_text("required for free bodies")
      .doc("Mass in air")
      .example("12000");
  s.key("centre_of_gravity", &Body::centre_of_gravity)
      .unit("m")
      .doc("Centre of gravity in body axes")
      .example("[0, 0, 0.2]");
  s.key("inertia", &Body::inertia)
      .unit("kg m^2")
      .default_text("required for free bodies")
      .doc("Inertia tensor about the CoG in body axes: [Ixx, Iyy, Izz], or 9 values row by row")
      .example("[1.4e4, 1.4e4, 0.8e4]");
  s.key("volume", &Body::volume).unit("m^3").at_least(0).doc("Displaced volume").example("3.2");
  s.key("centre_of_buoyancy", &Body::centre_of_buoyancy)
      .unit("m")
      .default_text("the centre of gravity")
      .doc("Centre of buoyancy in body axes; the body meets the water while it is below z = 0")
      .example("[0, 0, 0.5]");
  s.key("added_mass", &Body::added_mass)
      .unit("kg, kg m, kg m^2")
      .default_text("none")
      .doc(
          "Added mass about the CoG in body axes (surge, sway, heave, roll, pitch, yaw): 6 values (the "
          "diagonal) or 36 (row by row, symmetric)")
      .example("[3000, 3000, 6000, 800, 800, 500]");
  s.key("linear_damping", &Body::linear_damping)
      .unit("N s/m, N m s")
      .default_text("none")
      .doc("Linear damping per body axis (surge .. yaw), on the velocity relative to the water")
      .example("[0, 0, 0, 100, 100, 100]");
  s.key("quadratic_damping", &Body::quadratic_damping)
      .unit("N s^2/m^2, N m s^2")
      .default_text("none")
      .doc("Quadratic damping per body axis (surge .. yaw), on |v| v relative to the water")
      .example("[0, 0, 0, 50, 50, 50]");
  s.key("drag_area", &Body::drag_area)
      .unit("m^2")
      .at_least(0)
      .doc("Projected area normal to each body axis, for Morison drag at the CoG")
      .example("[4, 4, 9]");
  s.key("cd", &Body::cd)
      .unit("-")
      .at_least(0)
      .at_most(10)
      .doc("Drag coefficient per body axis")
      .example("[1, 1, 1.2]");
  s.array("connections", &Body::connections, connection, 0);
  s.optional_table("motion", &Body::motion, motion);
  return s;
}

TableSchema<Environment> environment_schema() {
  TableSchema<Environment> s("Water and gravity. Coordinates: z up, origin at the mean free surface.");
  s.key("water_depth", &Environment::water_depth)
      .unit("m")
      .required()
      .greater_than(0)
      .at_most(12000)
      .doc("Depth of the seabed under the origin")
      .example("300");
  s.key("water_density", &Environment::water_density)
      .unit("kg/m^3")
      .at_least(900)
      .at_most(1100)
      .doc("Sea water density")
      .example("1025");
  s.key("gravity", &Environment::gravity)
      .unit("m/s^2")
      .at_least(9.7)
      .at_most(9.9)
      .doc("Acceleration of gravity")
      .example("9.81");
  return s;
}

TableSchema<SimulationSettings> simulation_schema() {
  TableSchema<SimulationSettings> s("Duration, time step and recording of a time-domain run.");
  s.key("duration", &SimulationSettings::duration)
      .unit("s")
      .required()
      .greater_than(0)
      .doc("Simulated time after the static equilibrium")
      .example("600");
  s.key("time_step", &SimulationSettings::time_step)
      .unit("s")
      .greater_than(0)
      .default_text("automatic")
      .doc("Time step; absent = from the stiffest segment (explicit) or from accuracy (implicit)")
      .example("0.01");
  s.choice("integrator", &SimulationSettings::integrator,
           {{"explicit", Integrator::explicit_}, {"implicit", Integrator::implicit}})
      .doc("Time integration scheme")
      .example("\"explicit\"");
  s.choice("analysis", &SimulationSettings::analysis,
           {{"time", Analysis::time}, {"frequency", Analysis::frequency}, {"screen", Analysis::screen}})
      .doc(
          "How each run is evaluated: \"time\" simulates; \"frequency\" linearises about statics and gives "
          "the metrics from the response spectra (docs/frequency-domain.md lists which); \"screen\" "
          "evaluates in the frequency domain and repeats in the time domain the runs near a criterion's "
          "limit (within screen_margin); a study needs criteria for it ([[envelope.criteria]] or "
          "[[optimize.constraints]] on run metrics)")
      .example("\"frequency\"");
  s.key("screen_margin", &SimulationSettings::screen_margin)
      .unit("-")
      .at_least(0)
      .doc(
          "With analysis = \"screen\": a run goes to the time domain when a criterion's frequency-domain "
          "figure is within this share of its limit (|value / limit - 1| <= margin) or has no "
          "frequency-domain estimate; 0.25 is over twice the largest departure from the time domain "
          "measured in docs/frequency-domain.md (-11.7 %)")
      .example("0.25");
  s.key("ramp", &SimulationSettings::ramp)
      .unit("s")
      .at_least(0)
      .doc("Time over which the excitation is ramped in")
      .example("20");
  s.key("output_interval", &SimulationSettings::output_interval)
      .unit("s")
      .greater_than(0)
      .doc("Sampling interval of recorded time series")
      .example("0.1");
  s.key("rho_infinity", &SimulationSettings::rho_infinity)
      .unit("-")
      .at_least(0)
      .at_most(1)
      .doc(
          "Implicit scheme's spectral radius at infinite frequency: 0 damps the axial frequencies a long "
          "step "
          "cannot resolve, 1 is free of numerical damping")
      .example("0.5");
  s.key("heave_reference", &SimulationSettings::heave_reference)
      .doc(
          "Also run the model without heave compensation in the same water, for heave_reduction_factor "
          "(twice the cost)")
      .example("true");
  s.key("statistics_start", &SimulationSettings::statistics_start)
      .unit("s")
      .at_least(0)
      .default_text("the end of the ramp")
      .doc("Time from which run metrics are taken, to leave out the ramp and the start-up transient")
      .example("60.0");
  return s;
}

/// The Model's environment keys are split over [environment], [seabed] and [current] in the file.
struct ModelSchemas {
  TableSchema<Seabed> seabed = seabed_schema();
  TableSchema<Current> current = current_schema();
  TableSchema<Environment> environment = environment_schema();
  TableSchema<LineType> line_type = line_type_schema();
  TableSchema<RegularMotion> motion = motion_schema();
  TableSchema<Point> point = point_schema(motion);
  TableSchema<Payout> payout = payout_schema();
  TableSchema<HeaveController> controller = controller_schema();
  TableSchema<Winch> winch = winch_schema(controller);
  TableSchema<Compensator> compensator = compensator_schema();
  TableSchema<Line> line = line_schema(payout, winch);
  TableSchema<Buoy> buoy = buoy_schema();
  TableSchema<Connection> connection = connection_schema();
  TableSchema<Body> body = body_schema(motion, connection);
  TableSchema<SimulationSettings> simulation = simulation_schema();
  TableSchema<Model> model{"The top level of a model file."};

  ModelSchemas() {
    model.key("title", &Model::title).doc("What the model is, for reports").example("\"25 t module lift\"");
    model.table("environment", &Model::environment, environment, true);
    model.table(
        "seabed", [](Model& m) -> Seabed& { return m.environment.seabed; }, seabed, false);
    model.table(
        "current", [](Model& m) -> Current& { return m.environment.current; }, current, false);
    model.array("line_types", &Model::line_types, line_type, 1);
    model.array("points", &Model::points, point, 1);  // the other end may be a body's connection
    model.array("lines", &Model::lines, line, 1);
    model.array("buoys", &Model::buoys, buoy, 0);
    model.array("bodies", &Model::bodies, body, 0);
    model.table("simulation", &Model::simulation, simulation, true);
    model.optional_table("sea", &Model::sea, sea_schema());
    model.optional_table("vessel", &Model::vessel, vessel_schema());
    model.optional_table("compensator", &Model::compensator, compensator);
  }
};

}  // namespace

const TableSchema<model::Model>& model_schema() {
  static const ModelSchemas schemas;
  return schemas.model;
}

}  // namespace seacable::io::detail
