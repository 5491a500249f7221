// The surface current, wind and restoring on ships and surface buoys (see surface_loads.h).

#include "seadyn/solve/surface_loads.h"

#include <cmath>

#include "seadyn/physics/rotation.h"

namespace seadyn::solve {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

double Density(const model::Model& m, int fluid) {
  const double g = m.flags.gravity.acceleration;
  if (fluid >= static_cast<int>(m.fluids.size()) || !(g > 0.0)) return 0.0;
  return m.fluids[static_cast<std::size_t>(fluid)].specific_weight / g;
}

}  // namespace

bool SurfaceLoads::Setup(const model::Model& m, const model::Subanalysis& sub,
                         const RigidBodies& rigid, std::vector<std::string>* errors) {
  const std::size_t before = errors->size();
  ships_.clear();
  buoys_.clear();
  surface_buoy_.assign(static_cast<std::size_t>(m.node_count()), false);
  const model::Gravity& g = m.flags.gravity;
  if (sub.surface_current) {
    const model::SurfaceFlow& s = *sub.surface_current;
    current_ = Flow{s.speed, s.heading, s.ramp, s.turns, Density(m, 0)};
  }
  if (sub.wind) {
    const model::SurfaceFlow& s = *sub.wind;
    wind_ = Flow{s.speed, s.heading, s.ramp, s.turns, Density(m, 1)};
  }
  headings_ = start_headings();
  if (g.axis < 0) {
    if (has_flow()) {
      errors->push_back(
          "SURF and WIND need gravity (IDIR on the PROB record): their headings "
          "turn about the up axis");
    }
    return errors->size() == before;
  }
  vertical_ = g.axis;
  up_ = g.up();
  east_ = Eigen::Vector3d::Unit(g.axis == 0 ? 1 : 0);
  north_ = up_.cross(east_);
  if (current_.speed != 0.0 && !(current_.density > 0.0)) {
    errors->push_back(
        "SURF record: the surface current needs the water's specific weight "
        "(FLUI record 1)");
  }
  if (wind_.speed != 0.0 && !(wind_.density > 0.0)) {
    errors->push_back(
        "WIND record: wind loads need the air: a second fluid (FLUI record 2, "
        "above the water's surface) with its specific weight");
  }
  for (const RigidBodies::Body& b : rigid.bodies()) {
    if (b.ship < 0) continue;
    SetupShip(m, b, errors);
  }
  if (has_flow()) {
    for (const model::BodyLocation& bl : m.body_locations) {
      const model::Body& body = m.bodies[static_cast<std::size_t>(bl.body_index)];
      if (body.wind_drag == 0.0 && body.current_drag == 0.0) continue;
      buoys_.push_back(Buoy{bl.node.index(), body.wind_drag, body.current_drag});
      surface_buoy_[static_cast<std::size_t>(bl.node.index())] = true;
    }
  }
  return errors->size() == before;
}

bool SurfaceLoads::SetupShip(const model::Model& m, const RigidBodies::Body& body,
                             std::vector<std::string>* errors) {
  const int index = body.ship;
  const model::Ship& ship = m.ships[static_cast<std::size_t>(index)];
  const std::string name = "SHIP record " + std::to_string(index + 1) + " (ship at node " +
                           std::to_string(ship.node.number) + ")";
  Ship s;
  s.number = index + 1;
  s.position = body.position;
  s.angle = body.angle;
  s.particulars = ship.particulars();
  const physics::ShipParticulars& p = s.particulars;
  for (int k = 0; k < 3; ++k) {
    s.restoring[static_cast<std::size_t>(k)] =
        ship.restoring[static_cast<std::size_t>(k)] >= RigidBodies::kHeldRestoring
            ? 0.0
            : ship.restoring[static_cast<std::size_t>(k)];
  }
  // The heave/pitch coupling acts only when both are restored.
  s.restoring[3] = s.restoring[0] != 0.0 && s.restoring[2] != 0.0 ? ship.restoring[3] : 0.0;
  s.rest_height =
      m.flags.gravity.Height(m.nodes[static_cast<std::size_t>(ship.node.index())].position);
  s.rest_angles = m.nodes[static_cast<std::size_t>(ship.node.index() + 1)].position;
  const std::size_t before = errors->size();
  if (has_flow() && ship.load_source != 0) {
    if (ship.load_table < 0) {
      errors->push_back(name +
                        ": its loads are to come from an external ship load file "
                        "(NSFILE < 0 on the PROB record), which is not supported yet: give the "
                        "ship load data in the deck's fixed-format block (NSFILE > 0, appendix B)");
      return false;
    }
    if (!ship.load_model) {  // the builder said why, or the problem has no water
      errors->push_back(name + ": its load table cannot be scaled (FLUI record 1's water)");
      return false;
    }
    s.table = &*ship.load_model;
    ships_.push_back(std::move(s));
    return true;
  }
  // Appendix G: the builder has required the dimensions, WDEPTH above the draft, CR and L90
  // (words 4, 7, 10-13, 23, 24) of every LSHP 0 ship; the wind areas may be 0 there.
  if (wind_.speed != 0.0 && !(p.end_wind_area + p.side_wind_area > 0.0)) {
    errors->push_back(name +
                      ", words 8-9 (SAE, SAS): appendix G's wind load needs the ship's "
                      "wind areas");
  }
  if (current_.speed != 0.0) {
    s.current.water_density = current_.density;
    s.current.viscosity = m.fluids.empty() ? 0.0 : m.fluids.front().viscosity;
    s.current.l90 = ship.beam_flow_centre;
    if (!(s.current.viscosity > 0.0)) {
      errors->push_back(name +
                        ": appendix G-10's Reynolds number needs the water's kinematic "
                        "viscosity (FLUI record 1)");
    }
  }
  if (errors->size() != before) return false;
  ships_.push_back(s);
  return true;
}

SurfaceHeadings SurfaceLoads::TurnedBy(double turn) const {
  return {current_.heading + (current_.turns ? turn : 0.0),
          wind_.heading + (wind_.turns ? turn : 0.0)};
}

Eigen::Vector3d SurfaceLoads::Direction(double heading_deg) const {
  const double h = heading_deg * kDegree;
  return std::cos(h) * east_ + std::sin(h) * north_;
}

Eigen::Matrix3d SurfaceLoads::ShipAxes(const Eigen::Vector3d& theta) const {
  const Eigen::Matrix3d r = physics::RotationMatrix(theta);
  Eigen::Matrix3d axes;
  axes.col(0) = -(r * east_);
  axes.col(2) = r * up_;
  axes.col(1) = axes.col(2).cross(axes.col(0));
  return axes;
}

bool SurfaceLoads::ShipLoad(const Ship& s, const Eigen::Matrix3d& axes, double current_factor,
                            double wind_factor, Eigen::Vector3d* f, double* yaw,
                            std::string* why) const {
  const auto relative = [&](double heading) {
    const Eigen::Vector3d u = Direction(heading);
    return std::atan2(u.dot(axes.col(1)), u.dot(axes.col(0))) / kDegree;
  };
  physics::ShipLocalLoad total;
  physics::ShipLocalLoad l;
  const auto add = [&](double factor) {
    total.aft += factor * l.aft;
    total.starboard += factor * l.starboard;
    total.yaw += factor * l.yaw;
  };
  if (current_.speed != 0.0 && current_factor != 0.0) {
    const double theta = relative(headings_.current);
    if (!s.table) {
      l = physics::BuiltinCurrentLoad(s.particulars, s.current, current_.speed, theta);
    } else if (!s.table->Current(current_.speed, theta, &l, why)) {
      return false;
    }
    add(current_factor);
  }
  if (wind_.speed != 0.0 && wind_factor != 0.0) {
    const double theta = relative(headings_.wind);
    if (!s.table) {
      l = physics::BuiltinWindLoad(s.particulars, wind_.density, wind_.speed, theta);
    } else if (!s.table->Wind(wind_.speed, theta, &l, why)) {
      return false;
    }
    add(wind_factor);
  }
  *f = total.aft * axes.col(0) + total.starboard * axes.col(1);
  *yaw = total.yaw;
  return true;
}

bool SurfaceLoads::Loads(const Ship& s, const Eigen::Vector3d& theta, double current_factor,
                         double wind_factor, Eigen::Vector3d* f, Eigen::Vector3d* q) const {
  const Eigen::Matrix3d axes = ShipAxes(theta);
  double yaw = 0.0;
  if (!ShipLoad(s, axes, current_factor, wind_factor, f, &yaw, nullptr)) return false;
  *q = physics::RotationJacobian(theta).transpose() * (yaw * axes.col(2));
  return true;
}

Eigen::Matrix<double, 6, 3> SurfaceLoads::LoadJacobian(int i, double current_factor,
                                                       double wind_factor,
                                                       const Eigen::Vector3d& theta) const {
  constexpr double kStep = 1e-6;  // radians: the loads vary on the scale of degrees
  const Ship& s = ships_[static_cast<std::size_t>(i)];
  Eigen::Matrix<double, 6, 3> d = Eigen::Matrix<double, 6, 3>::Zero();
  if (!has_flow()) return d;
  Eigen::Vector3d fa, qa, fb, qb;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d a = theta;
    Eigen::Vector3d b = theta;
    a[j] += kStep;
    b[j] -= kStep;
    // Beyond a table's last heading the derivative is left out (the residual says why).
    if (!Loads(s, a, current_factor, wind_factor, &fa, &qa) ||
        !Loads(s, b, current_factor, wind_factor, &fb, &qb)) {
      return Eigen::Matrix<double, 6, 3>::Zero();
    }
    d.col(j).head<3>() = -(fa - fb) / (2.0 * kStep);
    d.col(j).tail<3>() = -(qa - qb) / (2.0 * kStep);
  }
  return d;
}

bool SurfaceLoads::Add(double current_factor, double wind_factor, const Eigen::VectorXd& x,
                       const std::vector<bool>& on_surface, Eigen::VectorXd* r,
                       std::string* why) const {
  for (const Ship& s : ships_) {
    const Eigen::Vector3d theta = x.segment<3>(3 * s.angle);
    const Eigen::Matrix3d axes = ShipAxes(theta);
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    double yaw = 0.0;
    if (has_flow() && !ShipLoad(s, axes, current_factor, wind_factor, &f, &yaw, why)) {
      return false;
    }
    Eigen::Vector3d q = physics::RotationJacobian(theta).transpose() * (yaw * axes.col(2));
    // Restoring (SHIP words 19-22) about the start pose, roll and pitch about the horizontal
    // axes at the ship's heading.
    if (s.restoring[0] != 0.0 || s.restoring[1] != 0.0 || s.restoring[2] != 0.0) {
      Eigen::Vector3d aft = axes.col(0) - axes.col(0).dot(up_) * up_;
      if (aft.norm() > 0.0) aft.normalize();
      const Eigen::Vector3d starboard = up_.cross(aft);
      const Eigen::Vector3d dtheta = theta - s.rest_angles;
      const double heave = up_.dot(x.segment<3>(3 * s.position)) - s.rest_height;
      const double roll = dtheta.dot(aft);
      const double pitch = dtheta.dot(starboard);
      f -= (s.restoring[0] * heave + s.restoring[3] * pitch) * up_;
      q -= s.restoring[1] * roll * aft +
           (s.restoring[2] * pitch + s.restoring[3] * heave) * starboard;
    }
    r->segment<3>(3 * s.position) += f;
    r->segment<3>(3 * s.angle) += q;
  }
  if (!has_flow()) return true;
  // BWND and BSCD are C_D·A (L²): F = ½ ρ C_D A |V| V (our reading; doc/readings.md), the
  // load factor multiplying the load, not the speed.
  const Eigen::Vector3d fc = 0.5 * current_factor * current_.density * current_.speed *
                             current_.speed * Direction(headings_.current);
  const Eigen::Vector3d fw =
      0.5 * wind_factor * wind_.density * wind_.speed * wind_.speed * Direction(headings_.wind);
  for (const Buoy& b : buoys_) {
    if (!on_surface[static_cast<std::size_t>(b.node)]) continue;
    r->segment<3>(3 * b.node) += b.current_area * fc + b.wind_area * fw;
  }
  return true;
}

}  // namespace seadyn::solve
