#pragma once
// MSAM (multi soft artificial muscle) actuator: eq. 2 and eq. 3 of the paper
// plus the syringe/linear-actuator sizing built on them.

namespace sare::model {

// Derivation of the defaults the paper leaves unstated (α, A_t, d_o)
// -----------------------------------------------------------------
// Figures to meet together: 50 N total at x = 60 mm (20 % of l_i = 300 mm),
// 3.81 MPa line pressure (eq. 3), 1055.2 N thrust for five 55.4 mm² syringes.
//
// 1. Force. Five muscles in parallel share 50 N: F_out = 10 N each. At x = 60 mm,
//    1 - 1/(1 + x/l_i) = 1 - 1/1.2 = 1/6 and k_c x = 126 N/m × 0.060 m = 7.56 N, so
//    α E A_t / 6 = 10 - 7.56 = 2.44 N  ->  α E A_t = 14.64 N  ->  α A_t = 14.64 / 1.2556
//    = 11.659764 mm² (E in MPa = N/mm²). Eq. 2 fixes only the product α A_t.
// 2. Pressure. Each muscle has its own syringe, so eq. 3 is per muscle with F_out = 10 N.
//    The paper's two figures are rounded differently: 3.81 MPa × 277 mm² = 1055.4 N,
//    while 1055.2 N / 277 mm² = 3.80939 MPa, which rounds to 3.81. We take the unrounded
//    P = 3.809386 MPa so both printed figures hold at their printed precision.
//    π/4 d_o² = F_out/P + α A_t/(1 + x/l_i) = 2.625094 + 9.716470 = 12.341564 mm²
//    ->  d_o = 3.964060 mm. d_o depends on α A_t only, not on α alone.
// 3. Splitting α A_t. The wall annulus A_t = π/4 (d_o² - d_i²) must be smaller than
//    π/4 d_o² = 12.34 mm², so α > 11.66 / 12.34 = 0.945: with per-muscle force the
//    "0.x" pre-stretch of small hydraulic filament muscles is impossible. We take
//    α = 1.0 (the microtubule stretched to twice its length when threaded into the coil),
//    giving A_t = 11.659764 mm² and d_i = 0.93 mm: a thick-walled silicone tube of
//    about 4 mm OD × 0.9 mm ID, a plausible stock size. (Reading eq. 3 with the 50 N
//    total instead would give d_o = 5.39 mm but mixes one tube's area with five muscles'
//    force, so we do not.)
//
// Fluid. "2 ml for 20 % strain" and "36.1 mm of stroke" agree only per syringe:
// 2000 mm³ / 55.4 mm² = 36.10 mm. So each muscle takes 2 ml from its own 3 ml
// syringe (10 ml in all), and the linear actuator pushes the five pistons together
// through the same 36.1 mm; thrust = P × 5 × 55.4 mm². Volume is taken linear in
// strain (the paper gives one point); this lumps tube, guide tube and syringe
// compliance together.

struct MsamParameters {
    double initialLengthMm = 300.0;        // l_i, per muscle
    double springConstantNPerM = 126.0;    // k_c, helical coil
    double youngsModulusMpa = 1.2556;      // E, silicone microtubule
    int muscleCount = 5;                   // five muscles in parallel, one syringe each
    double preStretch = 1.0;               // α (derived above)
    double tubeAreaMm2 = 11.659764;        // A_t (derived above)
    double tubeOuterDiameterMm = 3.964060; // d_o (derived above)
    double pistonAreaMm2 = 55.4;           // one 3 ml syringe
    double ratedStrain = 0.20;             // the paper's 20 % MSAM strain...
    double fluidMlAtRatedStrain = 2.0;     // ...takes 2 ml from EACH syringe (see "Fluid" above)
    double maxElongationMm = 72.0;         // model validity: 24 % strain (2.4 ml of a 3 ml syringe)
};

// All functions throw std::invalid_argument (message names the argument and its
// valid range) for arguments outside the model's range.
class MsamModel {
public:
    explicit MsamModel(const MsamParameters &parameters = {}); // validates the parameters
    const MsamParameters &parameters() const { return m_p; }

    double maxElongationMm() const { return m_p.maxElongationMm; }
    double maxStrain() const;

    // eq. 2: F_out = α E A_t (1 - 1/(1 + x/l_i)) + k_c x, one muscle; x in [0, maxElongationMm].
    double forcePerMuscleN(double elongationMm) const;
    double forceTotalN(double elongationMm) const; // all muscles in parallel
    // eq. 3: P = F_out (π/4 d_o² - α A_t/(1 + x/l_i))^-1, the line pressure of each muscle.
    double internalPressureMpa(double elongationMm) const;
    // Linear-actuator thrust to hold a line pressure in every syringe: P × muscleCount × piston area.
    double actuatorThrustN(double pressureMpa) const;
    double totalPistonAreaMm2() const;

    // Fluid and stroke. Volumes are PER SYRINGE (= per muscle); the actuator pushes all
    // pistons together, so one stroke value holds for every syringe.
    double volumeMlForStrain(double strain) const;      // strain as a fraction, [0, maxStrain]
    double totalVolumeMlForStrain(double strain) const; // all syringes together
    double strokeMmForVolume(double volumeMlPerSyringe) const;
    double strokeMmForStrain(double strain) const;
    double strainForStrokeMm(double strokeMm) const; // inverse, [0, stroke at maxStrain]

    double elongationMmForStrain(double strain) const; // x = ε l_i
    double strainForElongationMm(double elongationMm) const;

private:
    MsamParameters m_p;
};

} // namespace sare::model
