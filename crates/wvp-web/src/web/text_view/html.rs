//! The few HTML shapes every tab's text is made of: sections with headings, tables with a
//! caption and header cells with their scope, lists, and the lists of inputs and of errors.
//! Text is always set as text, never parsed as HTML.

use wasm_bindgen::prelude::JsValue;

use super::super::dom::add;

/// A `<section>` under `parent` with a heading of `level` (2 to 6): the outline a screen
/// reader's heading list shows.
pub fn section(
    parent: &web_sys::Element,
    level: u8,
    title: &str,
) -> Result<web_sys::Element, JsValue> {
    let s = add(parent, "section", None, None)?;
    add(&s, &format!("h{}", level.clamp(2, 6)), None, Some(title))?;
    Ok(s)
}

/// A paragraph.
pub fn para(parent: &web_sys::Element, class: Option<&str>, text: &str) -> Result<(), JsValue> {
    add(parent, "p", class, Some(text))?;
    Ok(())
}

/// A bulleted list.
pub fn list(parent: &web_sys::Element, items: &[String]) -> Result<(), JsValue> {
    let ul = add(parent, "ul", None, None)?;
    for item in items {
        add(&ul, "li", None, Some(item))?;
    }
    Ok(())
}

/// One row of a [`table`]: its header cell (the thing named) and its data cells.
pub struct Row {
    /// The row's header (`<th scope="row">`).
    pub head: String,
    /// Its cells.
    pub cells: Vec<String>,
}

impl Row {
    /// A row of one value: "name · value".
    pub fn pair(head: impl Into<String>, value: impl Into<String>) -> Self {
        Self {
            head: head.into(),
            cells: vec![value.into()],
        }
    }
}

/// A table with `caption`, a header row `columns` (the first names the row headers' column;
/// none for a table without column headers) and `rows`, each led by its row header; it
/// scrolls sideways on its own when wider than the page.
pub fn table(
    parent: &web_sys::Element,
    caption: &str,
    columns: &[&str],
    rows: &[Row],
) -> Result<web_sys::Element, JsValue> {
    let scroll = add(parent, "div", Some("table-scroll"), None)?;
    let table = add(&scroll, "table", None, None)?;
    add(&table, "caption", None, Some(caption))?;
    if !columns.is_empty() {
        let head = add(&table, "thead", None, None)?;
        let tr = add(&head, "tr", None, None)?;
        for c in columns {
            add(&tr, "th", None, Some(c))?.set_attribute("scope", "col")?;
        }
    }
    let body = add(&table, "tbody", None, None)?;
    for r in rows {
        let tr = add(&body, "tr", None, None)?;
        add(&tr, "th", None, Some(&r.head))?.set_attribute("scope", "row")?;
        for c in &r.cells {
            add(&tr, "td", None, Some(c))?;
        }
    }
    Ok(table)
}

/// A matrix as a table of its displayed values, captioned `caption` (visually hidden when
/// `show_caption` is false: a heading above already names it), with row and column numbers as
/// header cells that only a screen reader reads ("row 2, column 3" before the value).
pub fn matrix(
    parent: &web_sys::Element,
    caption: &str,
    show_caption: bool,
    rows: &[Vec<String>],
) -> Result<(), JsValue> {
    let hidden = Some("visually-hidden");
    let table = add(parent, "table", Some("matrix"), None)?;
    add(
        &table,
        "caption",
        (!show_caption).then_some("visually-hidden"),
        Some(caption),
    )?;
    let head = add(&table, "thead", None, None)?;
    let tr = add(&head, "tr", None, None)?;
    add(&tr, "th", hidden, Some("Row"))?.set_attribute("scope", "col")?;
    for c in 1..=rows.first().map_or(0, Vec::len) {
        add(&tr, "th", hidden, Some(&format!("Column {c}")))?.set_attribute("scope", "col")?;
    }
    let body = add(&table, "tbody", None, None)?;
    for (i, r) in rows.iter().enumerate() {
        let tr = add(&body, "tr", None, None)?;
        add(&tr, "th", hidden, Some(&format!("Row {}", i + 1)))?.set_attribute("scope", "row")?;
        for c in r {
            add(&tr, "td", None, Some(c))?;
        }
    }
    Ok(())
}

/// The tab's inputs, one row each: "Input" and "Value", under a heading of its own.
pub fn inputs(parent: &web_sys::Element, caption: &str, rows: &[Row]) -> Result<(), JsValue> {
    let s = section(parent, 2, "Inputs")?;
    let t = table(&s, caption, &["Input", "Value"], rows)?;
    t.set_class_name("inputs");
    Ok(())
}

/// The messages the tab shows now, under the heading "Errors", each in a list item of class
/// `text-view-error`; "None" when there are none.
pub fn errors(parent: &web_sys::Element, messages: &[String]) -> Result<(), JsValue> {
    let s = section(parent, 2, "Errors")?;
    s.set_class_name("text-view-errors");
    if messages.is_empty() {
        para(&s, None, "None: every input is accepted")?;
        return Ok(());
    }
    let ul = add(&s, "ul", None, None)?;
    for m in messages {
        add(&ul, "li", Some("text-view-error"), Some(m))?;
    }
    Ok(())
}

/// The tab's 3D views in words, each under its accessible name: the descriptions the core
/// computes from the data each view draws (`wvp_core::views::describe`), the same the views
/// give as their images' labels.
pub fn views(parent: &web_sys::Element, described: &[(&str, String)]) -> Result<(), JsValue> {
    if described.is_empty() {
        return Ok(());
    }
    let s = section(parent, 2, "Views")?;
    s.set_class_name("text-view-views");
    for (name, text) in described {
        let v = section(&s, 3, name)?;
        para(&v, None, text)?;
    }
    Ok(())
}
