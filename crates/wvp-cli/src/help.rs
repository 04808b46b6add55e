//! The help texts.

use crate::args::{HelpTopic, MAX_PRECISION};

/// The short usage shown after a usage error.
pub const USAGE: &str = "\
usage: wvp trace [--scene FILE] [--format table|json|csv] [--precision N] [--pixel-y down|up]
       wvp scene
       wvp notes [--format table|json]
       wvp check
       wvp help [COMMAND] | wvp --version";

fn overview() -> String {
    format!(
        "\
wvp {version}: the World-View-Projection pipeline of the slides' starship example, step by step

{USAGE}

Commands
  trace   every matrix and every vertex through every stage (default: the seed's starship)
  scene   print the starship as a scene file, to edit and feed back with trace --scene
  notes   where the slides are wrong or easy to misread, with computed evidence
  check   compare every number the seed's complete example prints with the computed trace

Run `wvp help COMMAND` for a command's flags.

Exit status: 0 success, 2 usage error or bad scene file, 1 output error.
",
        version = env!("CARGO_PKG_VERSION")
    )
}

fn trace() -> String {
    format!(
        "\
usage: wvp trace [--scene FILE] [--format table|json|csv] [--precision N] [--pixel-y down|up]

Traces a scene through the pipeline: Step I (world), II (view), III (clip), IV (NDC), V (pixels).

Flags
  --scene FILE       the scene file (JSON, see `wvp scene`); - reads standard input.
                     Default: the seed's starship.
  --format FORMAT    table (default): for people, rounded to --precision decimals
                     json: Trace::to_json(), full precision; the documented export shape
                     csv: kind,name,stage_or_row,x,y,z,w: one row per vertex and stage, then
                       one row per matrix row; full precision
  --precision N      decimals in the table, 0 to {MAX_PRECISION} (default 2, like the slides)
  --pixel-y down|up  the pixel convention to select: down is the Step V formula (row 0 at the
                     top), up is the slide's pixel table. Default: the scene's screen.pixel_y.
                     Both are always computed; this selects one (JSON: screen.pixel_y).
"
    )
}

const SCENE: &str = "\
usage: wvp scene

Prints the seed's starship as a scene file (JSON): a starting point for your own scenes.
  wvp scene > my.json      edit my.json, then
  wvp trace --scene my.json

Fields (angles in degrees; unknown fields are rejected)
  model.vertices     [{\"name\": \"A\", \"position\": [x, y, z]}, ...]  local coordinates
  model.edges        [[\"A\", \"B\"], ...]  pairs of vertex names
  ship.position      [x, y, z]  world units
  ship.rotation      {\"euler\": {\"yaw_deg\", \"pitch_deg\", \"roll_deg\"}}  R = Ry · Rx · Rz
                     or {\"quaternion\": {\"a\", \"b\", \"c\", \"d\"}}  a + ib + jc + kd, normalized
  ship.scale         [sx, sy, sz]
  camera.view        {\"look_in_direction\": {\"position\", \"yaw_deg\", \"pitch_deg\", \"roll_deg\"}}
                     or {\"look_at\": {\"eye\", \"target\", \"up\"}}
  camera.projection  {\"perspective\": {\"fov_y_deg\", \"aspect\", \"near\", \"far\"}}
                     or {\"parallel\": {\"half_height\", \"aspect\", \"near\", \"far\"}}
  camera.depth       \"negative_one_to_one\" (OpenGL) or \"zero_to_one\" (Vulkan, WebGPU)
  screen             {\"width\", \"height\"} in pixels (at least 2), \"pixel_y\": \"down\" or \"up\"
";

const NOTES: &str = "\
usage: wvp notes [--format table|json]

Lists where the seed disagrees with itself, with GLM or with the mathematics: id, severity,
location, what the slide says, what is correct, why, and evidence computed by the core.

Flags
  --format FORMAT  table (default) or json (the list of notes, serialized)
";

const CHECK: &str = "\
usage: wvp check

Compares every number the seed's complete example prints (matrices, clipping coordinates,
NDC, pixels) with the starship's computed trace, once reading the pixel table with y up and
once with y down, and lists the mismatches. Always exits 0: mismatches are findings, not
failures.
";

/// The help for one command, or the overview.
#[must_use]
pub fn text(topic: Option<HelpTopic>) -> String {
    match topic {
        None => overview(),
        Some(HelpTopic::Trace) => trace(),
        Some(HelpTopic::Scene) => SCENE.into(),
        Some(HelpTopic::Notes) => NOTES.into(),
        Some(HelpTopic::Check) => CHECK.into(),
    }
}
