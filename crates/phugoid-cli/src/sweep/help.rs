//! The long `--help` text of `phugoid sweep`: what a point is, what each parameter holds fixed and
//! recomputes (from the core's [`Parameter::effect`]), and the output columns.

use phugoid_core::{LiftDrag, Parameter, Status};

/// The `--help` text on what a sweep holds fixed and what it recomputes, from the core's
/// [`Parameter::effect`].
pub fn long_help() -> String {
    let given = LiftDrag::Given {
        cl: 0.0,
        cd: 0.0,
        cd_alpha: 0.0,
    };
    let mut s = String::from(
        "Without arguments: the paper's Figure 1 sweep (C_M,alpha) on the built-in Mechanics of Flight airplane, \
written to sweep.csv and sweep.svg in the current directory.\n\n\
Example: phugoid sweep --param cm_alpha --from -0.01 --to -3 --steps 101 --log --plot cma.svg -o cma.csv\n\n\
WHAT A POINT IS. The base case is copied, every swept dimensional parameter is written into it, the case is \
resolved (density from the standard atmosphere where an altitude is given; C_L from trim and C_D, C_D,alpha \
from the drag polar where the case has a polar and no C_L) and reduced by Eq. (4); swept derivatives \
(rx ... rm_q) and cd_over_cl then override the model. What each parameter holds fixed and recomputes:\n",
    );
    for p in Parameter::ALL {
        s.push_str(&format!(
            "  {} [{}]: {}.\n      case with cl, cd, cd_alpha given: {}\n",
            p.name(),
            p.unit(),
            p.description(),
            p.effect(Some(&given))
                .split_once(": ")
                .map_or(String::new(), |(_, e)| e.to_string())
        ));
        if matches!(
            p,
            Parameter::Airspeed
                | Parameter::Density
                | Parameter::Altitude
                | Parameter::Mass
                | Parameter::Weight
                | Parameter::WingArea
                | Parameter::Gravity
        ) {
            let polar = LiftDrag::Polar {
                polar: phugoid_core::DragPolar {
                    cd0: 0.0,
                    oswald: 1.0,
                    aspect_ratio: 1.0,
                },
                cl: None,
            };
            s.push_str(&format!(
                "      case with a drag polar and no cl (trimmed): {}\n",
                p.effect(Some(&polar))
                    .split_once(": ")
                    .map_or(String::new(), |(_, e)| e.to_string())
            ));
        }
    }
    let statuses: Vec<&str> = Status::ALL.iter().map(|s| s.name()).collect();
    s.push_str(&format!(
        "\nOUTPUT. Columns: the swept parameters by their input names; point_density, point_cl, point_cd, \
point_cd_alpha, point_n_alpha (dimensional cases: what the point resolved to); for each method <m>_re, <m>_im (upper-half-plane \
phugoid eigenvalue per unit tau; empty when the pair is real or the method does not apply), <m>_dominant_re, \
<m>_oscillatory, <m>_divergent, <m>_damping_ratio, <m>_period_s (when V0 and cbar are known); the exact pair's \
real roots when not oscillatory; the ratios Rs, Rd, Rp ({paper_ratios}; a full-model point: {full_ratios}); the damping split per tau and per second \
(Eqs. 40, 42, 47, in the form of those ratios); with V0 and cbar, the MIL-F-8785C levels (1-4, 4 worse than Level 3) \
exact_phugoid_level and exact_short_period_level for --category (or the case file's [condition] category), \
exact_short_period_level_A/_B/_C without one; and <m>_status ({statuses}). CSV starts with '#' lines: the \
case, each axis with what it holds fixed, and every column's unit (pandas: read_csv(..., comment='#')). \
-o FILE.parquet (or --format parquet) writes Apache Parquet: float64 columns (null where the CSV is empty), \
booleans for the flags, <m>_status as a dictionary-encoded string; the '#' lines in the key-value metadata \
(phugoid.header, phugoid.units, phugoid.columns); pandas: read_parquet(FILE). -o FILE.jsonl writes JSON \
lines. The exact phugoid is followed by continuity along the last axis.\n",
        statuses = statuses.join(", "),
        paper_ratios = phugoid_core::analysis::PAPER_RATIOS,
        full_ratios = phugoid_core::analysis::FULL_RATIOS,
    ));
    s
}
