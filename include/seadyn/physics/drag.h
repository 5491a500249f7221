#pragma once
/// \file
/// Drag coefficients (appendix C built-ins and user DRAG models) and the drag forces on line
/// elements and lumped bodies, with their derivatives for the tangent matrices.
///
/// Readings (doc/readings.md):
///  - Re = V d / nu (C-1, C-3, C-4): V the relative speed (sphere), its normal part |V_n|
///    (Re) or its tangential part |V_t| (Re_T), d the line's DIAM or the body's DBU.
///  - Sphere (C-2): C_D = 0 for Re <= 0.1; 0.044 + 13.46/sqrt(Re) for 0.1 < Re <= 1000 (the
///    OCR's "0.004 = 13.46/..." read as doc/readings.md says: it is continuous with 0.47 at 1000);
///    0.47 for 1000 < Re <= 1e5; 0.12 above.
///  - Cylinders and cables (C-5): C_N = 0 for Re <= 0.1; 0.45 + 5.93/Re^0.33 for
///    0.1 < Re <= 400; 1.27 for 400 < Re <= 1e5 (the manual writes both "Re <= 400" and
///    "400 <= Re": Re = 400 is taken in the first branch, as written first; its value there,
///    1.27106, is within 0.1 % of 1.27, so the choice hardly matters);
///    0.3 for Re > 1e5. (C-6): C_T = 0 for Re_T <= 0.1; 1.88/Re_T^0.74 for 0.1 < Re_T <=
///    100.55; 0.062 above.
///  - Selection (appendix C, 6.3 note 2): INDRAG = 0 -> the built-ins for every component;
///    INDRAG != 0 -> a component with drag code 0 uses the built-ins, one with code NUM != 0
///    calls user DRAG model NUM as DRAGCO(INDRAG, ITYPE, NUM, REN, RET, CN, CT), ITYPE 1
///    sphere, 2 cylindrical buoy, 3 cable (table 8-5). For a sphere CN is C_D and RET is 0.
///  - Line drag per unit stretched length (doc/readings.md): normal 1/2 rho C_N d |V_n| V_n,
///    tangential 1/2 rho C_T d |V_t| V_t, V = fluid velocity minus element velocity, split
///    along the element's direction n = (x2 - x1)/l. Element force = that times the stretched
///    length l, lumped half to each node.
///  - Sphere body: 1/2 rho C_D (pi D^2/4) |V| V.
///  - In-line cylindrical body (BLEN > 0): like a cable segment of diameter DBU and length
///    BLEN along the body's axis (CylinderAxis: the first two attached elements, 6.4 note 1),
///    C_N, C_T from ITYPE 2. With no attached element the axis is zero and all of V is normal.
///  - Derivatives: exact for the formulas above within a branch of the coefficient functions
///    (the coefficient's own slope dC/dRe included); at a branch boundary the slope of the
///    branch the value came from. User models: dC/dRe by central differences in Re (step
///    1e-6 max(Re, 1); one-sided near Re = 0). The flow velocity's dependence on position
///    (user CURU fields) is not included.

#include <Eigen/Core>
#include <array>
#include <string>

#include "seadyn/physics/fluid.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::physics {

/// The DRAGCO component type ITYPE (table 8-5, appendix H).
enum class DragShape {
  kSphere = 1,    ///< spherical buoy or lump (BODY BLEN = 0)
  kCylinder = 2,  ///< in-line cylindrical buoy (BODY BLEN > 0)
  kCable = 3,     ///< line element
};

/// Normal and tangential drag coefficients and their slopes with respect to the Reynolds
/// numbers (for a sphere cn is C_D and the tangential entries are 0).
struct DragCoefficients {
  double cn = 0.0;
  double ct = 0.0;
  double dcn_dren = 0.0;  ///< d C_N / d Re
  double dcn_dret = 0.0;  ///< d C_N / d Re_T (user models only)
  double dct_dren = 0.0;  ///< d C_T / d Re (user models only)
  double dct_dret = 0.0;  ///< d C_T / d Re_T
};

/// Appendix C sphere C_D(Re) (C-2); `*slope` (if non-null) gets dC_D/dRe.
double SphereDragCoefficient(double re, double* slope = nullptr);
/// Appendix C cylinder/cable normal C_N(Re) (C-5); `*slope` gets dC_N/dRe.
double NormalDragCoefficient(double re, double* slope = nullptr);
/// Appendix C cylinder/cable tangential C_T(Re_T) (C-6); `*slope` gets dC_T/dRe_T.
double TangentialDragCoefficient(double ret, double* slope = nullptr);
/// The built-ins for `shape`: sphere -> C_D(ren); cylinder and cable -> C_N(ren), C_T(ret).
DragCoefficients BuiltInDragCoefficients(DragShape shape, double ren, double ret);

/// The selection rule between built-in and user coefficients, for one problem.
/// Holds a non-owning pointer to the evaluator (which must outlive it); not thread-safe
/// (it uses the evaluator), create one per solver thread.
class DragCoefficientModel {
 public:
  /// `indrag`: PROB word 6 (0 = built-ins everywhere). `user` may be null when no component
  /// calls a user model (CheckUserModelReferences guarantees that the models exist).
  DragCoefficientModel(int indrag, UserModelEvaluator* user) : indrag_(indrag), user_(user) {}

  /// True when a component with drag code `drag_code` uses a user model.
  bool UsesUserModel(int drag_code) const { return indrag_ != 0 && drag_code != 0; }

  /// The coefficients of a component of `shape` with drag code `drag_code` (IDRG or IDRB) at
  /// Reynolds numbers `ren` (normal, or the sphere's) and `ret` (tangential; 0 for a sphere).
  /// False (with `*why`) when the user model is missing or gives a non-finite value;
  /// `*out` is then all zero.
  bool Evaluate(DragShape shape, int drag_code, double ren, double ret, DragCoefficients* out,
                std::string* why = nullptr);

  int indrag() const { return indrag_; }

 private:
  /// The coefficients of a user model without Reynolds dependence
  /// (UserModelEvaluator::DragDependsOnReynolds false), per (drag code, shape): evaluated once,
  /// slopes zero. Fixed capacity (no allocation); beyond it such models are evaluated each call.
  struct ConstantEntry {
    int drag_code = 0;
    DragShape shape = DragShape::kCable;
    double cn = 0.0;
    double ct = 0.0;
  };
  static constexpr int kConstantCapacity = 8;

  int indrag_ = 0;
  UserModelEvaluator* user_ = nullptr;
  std::array<ConstantEntry, kConstantCapacity> constants_{};
  int constant_count_ = 0;
};

/// Drag on a straight segment (line element or cylindrical body).
struct SegmentDrag {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< total drag (F); half to each node
  /// d force / d axis, axis = x2 - x1 (for an element: d force / d x2 = -d force / d x1).
  /// Zero for a cylindrical body (its axis is not a free variable here).
  Eigen::Matrix3d d_force_d_axis = Eigen::Matrix3d::Zero();
  /// d force / d V, V the relative velocity (for nodal velocities v1, v2 with
  /// V = U - (v1 + v2)/2: d force / d v_k = -1/2 d_force_d_velocity).
  Eigen::Matrix3d d_force_d_velocity = Eigen::Matrix3d::Zero();
  double normal_speed = 0.0;         ///< |V_n| (L/T)
  double tangential_speed = 0.0;     ///< |V_t| (L/T)
  double reynolds_normal = 0.0;      ///< Re
  double reynolds_tangential = 0.0;  ///< Re_T
  DragCoefficients coefficients;
};

/// Drag on line element with axis `axis` = x2 - x1 (its length is the stretched length),
/// diameter `diameter` (DIAM), relative velocity `velocity` (fluid minus element, L/T) in
/// `fluid`, drag code `drag_code` (IDRG). No fluid (fluid.valid() false), zero length, zero
/// diameter: zero drag, true. False (with `*why`) only when the coefficient model fails.
/// `axis_derivative` false: d_force_d_axis is left zero (the residual of the time domain
/// needs only the force and d force / d V; LineDragAxisDerivative gives it later on demand).
bool LineDrag(const Eigen::Vector3d& axis, const Eigen::Vector3d& velocity, double diameter,
              const FluidState& fluid, int drag_code, DragCoefficientModel* coefficients,
              SegmentDrag* out, std::string* why = nullptr, bool axis_derivative = true);

/// The force (F) and the diagonal of d force / d V (F T/L) of LineDrag, with the coefficients
/// found, without the matrices (the time-domain residual's need): the same numbers as
/// LineDrag's force and d_force_d_velocity.diagonal(). False (with `*why`) as LineDrag.
bool LineDragForce(const Eigen::Vector3d& axis, const Eigen::Vector3d& velocity, double diameter,
                   const FluidState& fluid, int drag_code, DragCoefficientModel* coefficients,
                   Eigen::Vector3d* force, Eigen::Vector3d* d_force_d_velocity_diagonal,
                   DragCoefficients* found, std::string* why = nullptr);

/// LineDrag's d_force_d_axis (F/L) for the same axis, velocity, diameter and fluid, from the
/// coefficients LineDrag found (SegmentDrag::coefficients), without calling the coefficient
/// model again: the same number LineDrag gives with axis_derivative true. Zero where
/// LineDrag's is zero (no fluid, zero length or diameter).
Eigen::Matrix3d LineDragAxisDerivative(const Eigen::Vector3d& axis, const Eigen::Vector3d& velocity,
                                       double diameter, const FluidState& fluid,
                                       const DragCoefficients& coefficients);

/// The symmetric part of LineDrag's d_force_d_velocity (F T/L) for the same axis, velocity,
/// diameter and fluid, from the coefficients LineDrag found, without calling the coefficient
/// model again. Without Reynolds slopes it is d_force_d_velocity itself (symmetric: the normal
/// part c_n·(|V_n|·(I − n nᵀ) + V_n V_nᵀ/|V_n|), the axial 2 c_t |V_t| n nᵀ); the slopes' cross
/// terms between the normal and axial directions are not symmetric and are halved into both
/// entries. Its diagonal is LineDragForce's d_force_d_velocity_diagonal. For the damping
/// matrix of Newmark's effective tangent and of TSSS. Zero where LineDrag's is zero.
Eigen::Matrix3d LineDragVelocityJacobian(const Eigen::Vector3d& axis,
                                         const Eigen::Vector3d& velocity, double diameter,
                                         const FluidState& fluid,
                                         const DragCoefficients& coefficients);

/// Drag on a segment of fixed length `length` along the unit (or zero) direction `direction`:
/// the in-line cylindrical body (shape kCylinder) of diameter DBU and length BLEN.
/// d_force_d_axis is left zero.
bool FixedSegmentDrag(const Eigen::Vector3d& direction, double length,
                      const Eigen::Vector3d& velocity, double diameter, const FluidState& fluid,
                      DragShape shape, int drag_code, DragCoefficientModel* coefficients,
                      SegmentDrag* out, std::string* why = nullptr);

/// Drag on a sphere (or lump) of diameter `diameter` (DBU).
struct SphereDrag {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();               ///< (F)
  Eigen::Matrix3d d_force_d_velocity = Eigen::Matrix3d::Zero();  ///< d force / d V
  double reynolds = 0.0;
  DragCoefficients coefficients;  ///< cn = C_D
};

bool SphereBodyDrag(const Eigen::Vector3d& velocity, double diameter, const FluidState& fluid,
                    int drag_code, DragCoefficientModel* coefficients, SphereDrag* out,
                    std::string* why = nullptr);

}  // namespace seadyn::physics
