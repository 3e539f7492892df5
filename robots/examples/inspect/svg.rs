//! A small SVG writer of the example's own.
//!
//! The drawing needs eight element types (`svg`, `g`, `rect`, `line`,
//! `path`, `circle`, `ellipse`, `text`) with plain attributes: the only
//! rules to get right are escaping text and attribute values, closing what
//! is opened and writing numbers the same way every run. A hundred lines do
//! that, which is less to read and to trust than an SVG crate's document
//! model, and keeps the example's dependencies to the workspace's own.

use std::fmt::Write;

/// An element's attributes: `attrs!["x" => num(1.0), "fill" => "red"]`,
/// each value anything with `to_string`.
macro_rules! attrs {
    ($($name:literal => $value:expr),* $(,)?) => {
        &[$(($name, ($value).to_string())),*][..]
    };
}
pub(crate) use attrs;

/// Attribute names and values, in the order written.
pub type Attributes<'a> = [(&'a str, String)];

/// An SVG document being written, one element a line, nested groups
/// indented.
pub struct Svg {
    text: String,
    /// The elements open, outermost first.
    open: Vec<String>,
}

/// A number as an attribute value: two decimals (a hundredth of a pixel),
/// never `-0.00`, so equal drawings are equal bytes.
pub fn num(value: f64) -> String {
    let text = format!("{value:.2}");
    match text.as_str() {
        "-0.00" => "0.00".to_string(),
        _ => text,
    }
}

/// `text` with `&`, `<`, `>` and `"` escaped, for element text and
/// double-quoted attribute values.
pub fn escape(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for character in text.chars() {
        match character {
            '&' => escaped.push_str("&amp;"),
            '<' => escaped.push_str("&lt;"),
            '>' => escaped.push_str("&gt;"),
            '"' => escaped.push_str("&quot;"),
            other => escaped.push(other),
        }
    }
    escaped
}

impl Svg {
    /// An empty document; its size is given when it is finished.
    pub fn new() -> Self {
        Svg {
            text: String::new(),
            open: vec!["svg".to_string()],
        }
    }

    fn start(&mut self, tag: &str, attributes: &Attributes) {
        self.indent();
        self.text.push('<');
        self.text.push_str(tag);
        for (name, value) in attributes {
            // Writing to a String cannot fail.
            let _ = write!(self.text, " {name}=\"{}\"", escape(value));
        }
    }

    fn indent(&mut self) {
        for _ in 0..self.open.len() {
            self.text.push_str("  ");
        }
    }

    /// `<tag attributes>`, the elements after it inside until [`Svg::close`].
    pub fn open(&mut self, tag: &str, attributes: &Attributes) {
        self.start(tag, attributes);
        self.text.push_str(">\n");
        self.open.push(tag.to_string());
    }

    /// The end tag of the innermost element open.
    pub fn close(&mut self) {
        if let Some(tag) = self.open.pop() {
            self.indent();
            let _ = writeln!(self.text, "</{tag}>");
        }
    }

    /// `<tag attributes/>`.
    pub fn leaf(&mut self, tag: &str, attributes: &Attributes) {
        self.start(tag, attributes);
        self.text.push_str("/>\n");
    }

    /// `<text attributes>content</text>`.
    pub fn text(&mut self, attributes: &Attributes, content: &str) {
        self.start("text", attributes);
        let _ = writeln!(self.text, ">{}</text>", escape(content));
    }

    /// The document, `width` × `height` pixels (its viewBox the same) on
    /// white, every element closed.
    pub fn finish(mut self, width: f64, height: f64) -> String {
        while self.open.len() > 1 {
            self.close();
        }
        let (w, h) = (num(width), num(height));
        let mut document = Svg {
            text: String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"),
            open: Vec::new(),
        };
        document.start(
            "svg",
            attrs![
                "xmlns" => "http://www.w3.org/2000/svg",
                "width" => w,
                "height" => h,
                "viewBox" => format!("0 0 {w} {h}"),
                "font-family" => "DejaVu Sans, Helvetica, Arial, sans-serif",
            ],
        );
        document.text.push_str(">\n");
        document.open.push("svg".to_string());
        document.leaf(
            "rect",
            attrs!["width" => w, "height" => h, "fill" => "white"],
        );
        document.text.push_str(&self.text);
        document.close();
        document.text
    }
}

#[cfg(test)]
mod tests {
    use super::{escape, num, Svg};

    #[test]
    fn numbers_and_text_are_written_one_way() {
        assert_eq!(num(-0.001), "0.00");
        assert_eq!(num(1.005_1), "1.01");
        assert_eq!(escape(r#"a<b & "c">"#), "a&lt;b &amp; &quot;c&quot;&gt;");
        let mut svg = Svg::new();
        svg.open("g", attrs!["id" => "a"]);
        svg.text(attrs!["x" => 1], "θ < 1");
        let text = svg.finish(10.0, 20.0);
        assert!(text.contains("<text x=\"1\">θ &lt; 1</text>"));
        assert!(text.trim_end().ends_with("</svg>"));
        let document = roxmltree::Document::parse(&text).unwrap();
        assert_eq!(
            document.root_element().attribute("viewBox"),
            Some("0 0 10.00 20.00")
        );
    }
}
