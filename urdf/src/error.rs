//! Where a problem is and what it is: [`Position`], [`Subject`],
//! [`Diagnostic`], and [`UrdfError`], every problem of one reading.

use std::fmt;
use std::ops::Range;

/// A place in the URDF's text: line and column (both from 1, the column in
/// characters) and the byte range of the element or attribute value.
///
/// # Example
///
/// ```
/// use screwgen_urdf::Position;
///
/// let at = Position::of("<robot>\n  <link/>", 10..17);
/// assert_eq!((at.line, at.column), (2, 3));
/// assert_eq!(at.range, 10..17);
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Position {
    /// The line, from 1.
    pub line: usize,
    /// The column, from 1, in characters.
    pub column: usize,
    /// The bytes of `text` it covers.
    pub range: Range<usize>,
}

impl Position {
    /// The position of the bytes `range` of `text`, its line and column
    /// counted from the start of the range.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::Position;
    ///
    /// // 'ç' is two bytes and one character.
    /// let at = Position::of("ab\nçd", 5..6);
    /// assert_eq!((at.line, at.column), (2, 2));
    /// ```
    pub fn of(text: &str, range: Range<usize>) -> Self {
        let before = &text[..range.start.min(text.len())];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Position {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
            range,
        }
    }
}

/// What a [`Diagnostic`] is about: the file, or one of the links asked for.
///
/// # Example
///
/// ```
/// use screwgen_urdf::{read_chain, Subject};
///
/// let urdf = r#"<robot name="r"><link name="a"/></robot>"#;
/// let error = read_chain(urdf, "a", "b").unwrap_err();
/// assert_eq!(error.diagnostics()[0].subject, Subject::Tip);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Subject {
    /// The file's content.
    File,
    /// The `base` link asked for.
    Base,
    /// The `tip` link asked for.
    Tip,
    /// Entry `i` (from 0) of the `frames` asked for.
    Frame(usize),
}

/// One problem: what it is about, where in the file (when it is about one
/// place), and what is wrong (lowercase, no trailing period).
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_chain;
///
/// let error = read_chain("<sdf/>", "a", "b").unwrap_err();
/// let diagnostic = &error.diagnostics()[0];
/// assert_eq!(diagnostic.position.as_ref().map(|at| at.line), Some(1));
/// assert_eq!(diagnostic.message, "a URDF's root element is `<robot>`, found `<sdf>`");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Diagnostic {
    /// What it is about.
    pub subject: Subject,
    /// Where in the file, if it is about one place.
    pub position: Option<Position>,
    /// What is wrong.
    pub message: String,
}

impl Diagnostic {
    /// A problem with the file's content at `position`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::{Diagnostic, Subject};
    ///
    /// let problem = Diagnostic::in_file(None, "the file is empty");
    /// assert_eq!(problem.subject, Subject::File);
    /// ```
    pub fn in_file(position: Option<Position>, message: impl Into<String>) -> Self {
        Diagnostic {
            subject: Subject::File,
            position,
            message: message.into(),
        }
    }

    /// A problem with the link asked for as `subject`, at no place of the file.
    pub(crate) fn about(subject: Subject, message: impl Into<String>) -> Self {
        Diagnostic {
            subject,
            position: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for Diagnostic {
    /// `line:column: message`, or the message alone when it is about no
    /// place of the file.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.position {
            Some(at) => write!(f, "{}:{}: {}", at.line, at.column, self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// Every problem found reading a URDF (at least one), and the file it was
/// read from if the caller named it.
///
/// `Display` writes one problem a line, as a compiler would:
/// `file:line:column: message` (`line:column: message` without a file; the
/// message alone for a problem at no place, such as a `base` that is not a
/// link). [`line`](Self::line), [`column`](Self::column) and
/// [`message`](Self::message) are those of the first problem.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_chain;
///
/// let urdf = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <joint type=\"fixed\"/>\n</robot>";
/// let error = read_chain(urdf, "a", "a").unwrap_err().with_file("robot.urdf");
/// assert_eq!((error.line(), error.column()), (Some(3), Some(3)));
/// assert_eq!(error.message(), "a `<joint>` needs the attribute `name`");
/// assert!(error.to_string().starts_with("robot.urdf:3:3: a `<joint>` needs the attribute `name`"));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UrdfError {
    diagnostics: Vec<Diagnostic>,
    file: Option<String>,
}

impl UrdfError {
    /// The error of `diagnostics`.
    ///
    /// # Panics
    ///
    /// If `diagnostics` is empty: an error has at least one problem.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::{Diagnostic, UrdfError};
    ///
    /// let error = UrdfError::new(vec![Diagnostic::in_file(None, "no joints")]);
    /// assert_eq!(error.to_string(), "no joints");
    /// ```
    pub fn new(diagnostics: Vec<Diagnostic>) -> Self {
        assert!(
            !diagnostics.is_empty(),
            "a URDF error has at least one problem"
        );
        UrdfError {
            diagnostics,
            file: None,
        }
    }

    /// The same error, naming `file` (a path as the user wrote it) in its
    /// messages.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// let error = read_chain("<robot><link></robot>", "a", "b").unwrap_err().with_file("arm.urdf");
    /// assert_eq!(error.file(), Some("arm.urdf"));
    /// assert_eq!(
    ///     error.to_string(),
    ///     "arm.urdf:1:14: not well-formed XML: expected 'link' tag, not 'robot'"
    /// );
    /// ```
    pub fn with_file(mut self, file: impl Into<String>) -> Self {
        self.file = Some(file.into());
        self
    }

    /// The file named by [`with_file`](Self::with_file), if any.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// assert_eq!(read_chain("<robot", "a", "b").unwrap_err().file(), None);
    /// ```
    pub fn file(&self) -> Option<&str> {
        self.file.as_deref()
    }

    /// Every problem, in the order found.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// let urdf = r#"<robot name="r"><link name="a"/></robot>"#;
    /// // Neither link is there: two problems.
    /// assert_eq!(read_chain(urdf, "x", "y").unwrap_err().diagnostics().len(), 2);
    /// ```
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics
    }

    /// The problems, taking them out of the error.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// let problems = read_chain("<sdf/>", "a", "b").unwrap_err().into_diagnostics();
    /// assert_eq!(problems.len(), 1);
    /// ```
    pub fn into_diagnostics(self) -> Vec<Diagnostic> {
        self.diagnostics
    }

    /// The first problem's line (from 1), if it is at a place of the file.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// assert_eq!(read_chain("\n<sdf/>", "a", "b").unwrap_err().line(), Some(2));
    /// ```
    pub fn line(&self) -> Option<usize> {
        self.first().position.as_ref().map(|at| at.line)
    }

    /// The first problem's column (from 1, in characters), if it is at a
    /// place of the file.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// assert_eq!(read_chain("  <sdf/>", "a", "b").unwrap_err().column(), Some(3));
    /// ```
    pub fn column(&self) -> Option<usize> {
        self.first().position.as_ref().map(|at| at.column)
    }

    /// What is wrong, for the first problem.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::read_chain;
    ///
    /// let error = read_chain("<sdf/>", "a", "b").unwrap_err();
    /// assert_eq!(error.message(), "a URDF's root element is `<robot>`, found `<sdf>`");
    /// ```
    pub fn message(&self) -> &str {
        &self.first().message
    }

    fn first(&self) -> &Diagnostic {
        &self.diagnostics[0]
    }
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (index, diagnostic) in self.diagnostics.iter().enumerate() {
            if index > 0 {
                f.write_str("\n")?;
            }
            match (&self.file, &diagnostic.position) {
                (Some(file), Some(_)) => write!(f, "{file}:{diagnostic}")?,
                (Some(file), None) => write!(f, "{file}: {diagnostic}")?,
                (None, _) => write!(f, "{diagnostic}")?,
            }
        }
        Ok(())
    }
}

impl std::error::Error for UrdfError {}

impl From<Vec<Diagnostic>> for UrdfError {
    fn from(diagnostics: Vec<Diagnostic>) -> Self {
        UrdfError::new(diagnostics)
    }
}
