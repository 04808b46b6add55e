//! A vertex's coordinates at one stage of the trace, shared by the table and CSV formats.

use wvp_core::VertexTrace;

/// How many components a stage has: 3 for p_M and NDC, 2 for pixels, 4 for the homogeneous
/// stages (and for a stage this CLI does not know).
#[must_use]
pub fn stage_len(key: &str) -> usize {
    match key {
        "object" | "ndc" => 3,
        "pixel" | "pixel_y_up" => 2,
        _ => 4,
    }
}

/// The coordinates of `v` at the stage with this key (`object`, `local`, … as in
/// `Trace::stages`).
///
/// `None` for a stage key this CLI does not know (a newer core); `Some(Err(reason))` when the
/// vertex has no value at this stage, such as NDC and pixels for w ≤ 0.
#[must_use]
pub fn stage_values(v: &VertexTrace, key: &str) -> Option<Result<Vec<f64>, String>> {
    let no_pixel = || {
        v.error()
            .map_or_else(|| "no pixel".to_string(), |e| format!("no pixel: {e}"))
    };
    Some(match key {
        "object" => Ok(v.object.to_array().to_vec()),
        "local" => Ok(v.local.to_array().to_vec()),
        "world" => Ok(v.world.to_array().to_vec()),
        "view" => Ok(v.view.to_array().to_vec()),
        "clip" => Ok(v.clip.to_array().to_vec()),
        "ndc" => match &v.ndc {
            Ok(n) => Ok(n.to_array().to_vec()),
            Err(e) => Err(e.to_string()),
        },
        "pixel" => v.pixel.map(|p| p.to_array().to_vec()).ok_or_else(no_pixel),
        "pixel_y_up" => v
            .pixel_y_up
            .map(|p| p.to_array().to_vec())
            .ok_or_else(no_pixel),
        _ => return None,
    })
}
