//! The trace of the current scene and its comparison with the slide, computed once per change.

use wvp_core::pipeline::{MatrixSteps, PartialTrace, StepError, Trace, VertexTrace};
use wvp_core::seed::{self, Comparison};
use wvp_core::{Scene, SceneError};

/// The trace of the current scene and its comparison with the slide, computed when the scene
/// changes.
pub struct Computed {
    /// The scene they were computed from.
    pub scene: Scene,
    /// Its trace, or why it has none.
    pub trace: Result<Trace, SceneError>,
    /// Steps I, II and III on their own: those whose inputs are good stand when the trace
    /// fails, and the others say why.
    pub steps: MatrixSteps,
    /// Every stage of every vertex (empty without a trace): the trace keeps only pixels and
    /// flags per vertex, the tables and views show all stages.
    pub vertices: Vec<VertexTrace>,
    /// Every printed number of the slide next to the computed one (empty without a trace).
    pub comparisons: Vec<Comparison>,
    /// The trace as the export JSON, or `{"error": …, "field": …}`: made when first asked for
    /// (a script or an export), not on every edit.
    json: std::cell::OnceCell<String>,
}

impl Computed {
    /// Brings them up to date with `scene` (nothing to do when it is the scene they are of).
    pub fn update(&mut self, scene: &Scene) {
        if self.scene != *scene {
            *self = Self::of(scene);
        }
    }

    /// The trace as the export JSON, or a JSON object `{"error": …, "field": …}`.
    pub fn json(&self) -> &str {
        self.json.get_or_init(|| match &self.trace {
            Ok(t) => t.to_json(),
            Err(e) => serde_json::json!({ "error": e.to_string(), "field": e.field() }).to_string(),
        })
    }

    /// Computes them for `scene`.
    #[must_use]
    pub fn of(scene: &Scene) -> Self {
        let PartialTrace { steps, full } = wvp_core::pipeline::trace_partial(scene);
        let trace = full.map_err(StepError::into_cause);
        let comparisons = trace
            .as_ref()
            .map(|t| seed::compare(t, t.screen.pixel_y))
            .unwrap_or_default();
        let vertices = trace.as_ref().map(Trace::vertices).unwrap_or_default();
        Self {
            scene: scene.clone(),
            trace,
            steps,
            vertices,
            comparisons,
            json: std::cell::OnceCell::new(),
        }
    }
}
