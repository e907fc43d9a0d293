//! The clear-text encoding of ISO 10303-21 ("Part 21"): a STEP file's text → its DATA records.
//!
//! Takes the whole text; gives an `Exchange`: every `#n = …;` record of the DATA sections by
//! number, with its entity name, parsed again into an `Entity` when asked for (`entity`). The
//! file frame (`ISO-10303-21;`, `HEADER; … ENDSEC;`, one or more `DATA; … ENDSEC;`,
//! `END-ISO-10303-21;`) and every record's syntax are checked once, up front, so a truncated or
//! malformed file fails before any geometry is read; the values are kept only while a record
//! is being read, so memory stays a small multiple of the record count, not of the text.
//! Parameters: `$`, `*`, `#n`, integers, reals (`1.E-07`, `2.`), strings (`''` for an
//! apostrophe; `\` directives kept as written), enumerations (`.T.`), lists, typed parameters
//! (`LENGTH_MEASURE(1.E-07)`); a record is a simple entity `NAME(…)` or a complex one
//! `(A(…) B(…))`. Comments `/* … */` may stand wherever white space may. Binary literals are
//! refused (pulleygen never writes one).

use std::collections::HashMap;

/// Lists and typed values nested deeper than this are refused (pulleygen's deepest is 3: a
/// surface's grid, its rows, their references).
const MAX_DEPTH: usize = 16;

/// One parameter value.
#[derive(Clone, Debug, PartialEq)]
pub enum Parameter {
    /// `$`: not given.
    Null,
    /// `*`: derived by the schema.
    Derived,
    /// `#n`.
    Ref(u64),
    /// An integer.
    Int(i64),
    /// A real.
    Real(f64),
    /// A string's content, `''` read as `'`.
    Str(String),
    /// An enumeration's name, without its dots.
    Enum(String),
    /// `( … )`.
    List(Vec<Parameter>),
    /// `NAME(value)`.
    Typed(String, Box<Parameter>),
}

/// One simple entity: its name and parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Simple {
    /// The entity's name as written (upper case in files).
    pub name: String,
    /// Its parameters.
    pub args: Vec<Parameter>,
}

/// A record's entity: simple, or complex (several simple entities in one record).
#[derive(Clone, Debug, PartialEq)]
pub enum Entity {
    /// `NAME(…)`.
    Simple(Simple),
    /// `(A(…) B(…) …)`.
    Complex(Vec<Simple>),
}

/// Where a record stands in the text.
#[derive(Clone, Copy, Debug)]
struct RecordAt<'a> {
    /// Byte offset of the entity, just after `=`.
    at: usize,
    /// The simple entity's name ("" for a complex one).
    name: &'a str,
}

/// The DATA records by number.
type Records<'a> = HashMap<u64, RecordAt<'a>>;

/// A checked exchange structure: its text and its DATA records by number.
#[derive(Debug)]
pub struct Exchange<'a> {
    text: &'a str,
    records: Records<'a>,
}

impl<'a> Exchange<'a> {
    /// The exchange structure of `text`, every record's syntax checked. An error in a text
    /// that does not end with `END-ISO-10303-21;` says that the file may be truncated.
    pub fn parse(text: &'a str) -> Result<Exchange<'a>, String> {
        let mut c = Cursor { text, at: 0 };
        let mut records = HashMap::new();
        c.exchange(&mut records).map_err(|e| {
            let whole = text.trim_end().ends_with("END-ISO-10303-21;");
            if whole || e.contains("truncated?") {
                e
            } else {
                format!("{e} (the file does not end with END-ISO-10303-21;: truncated?)")
            }
        })?;
        Ok(Exchange { text, records })
    }

    /// The entity of record `#id`, or None when there is no such record.
    pub fn entity(&self, id: u64) -> Option<Result<Entity, String>> {
        let slot = self.records.get(&id)?;
        let mut c = Cursor {
            text: self.text,
            at: slot.at,
        };
        Some(c.entity())
    }

    /// The numbers of the records whose simple entity is `name`, ascending.
    pub fn named(&self, name: &str) -> Vec<u64> {
        let mut ids: Vec<u64> = self
            .records
            .iter()
            .filter(|(_, s)| s.name == name)
            .map(|(&id, _)| id)
            .collect();
        ids.sort_unstable();
        ids
    }
}

/// A position in the text, read forward.
struct Cursor<'a> {
    text: &'a str,
    at: usize,
}

impl<'a> Cursor<'a> {
    fn bytes(&self) -> &'a [u8] {
        self.text.as_bytes()
    }

    /// `message` at the current line.
    fn error(&self, message: &str) -> String {
        let line = 1 + self.bytes()[..self.at.min(self.text.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        format!("line {line}: {message}")
    }

    /// What comes next, in words (for "expected …, found …"): the rest of the line, up to
    /// 20 characters.
    fn found(&self) -> String {
        let rest = self.text[self.at..].lines().next().unwrap_or("");
        if rest.is_empty() && self.at >= self.text.len() {
            return "the end of the file (truncated?)".into();
        }
        format!("{:?}", rest.chars().take(20).collect::<String>())
    }

    /// The whole exchange structure, its DATA records into `records`.
    fn exchange(&mut self, records: &mut Records<'a>) -> Result<(), String> {
        self.word("ISO-10303-21")?;
        self.expect(b';')?;
        self.word("HEADER")?;
        self.expect(b';')?;
        while self.keyword()? != "ENDSEC" {
            self.expect(b'(')?;
            self.params(1)?;
            self.expect(b';')?;
        }
        self.expect(b';')?;
        self.word("DATA")?;
        loop {
            self.data_section(records)?;
            let at = self.at;
            match self.keyword()? {
                "DATA" => continue,
                "END-ISO-10303-21" => break,
                other => {
                    self.at = at;
                    return Err(
                        self.error(&format!("expected DATA or END-ISO-10303-21, found {other}"))
                    );
                }
            }
        }
        self.expect(b';')?;
        self.skip_space()?;
        if self.at < self.text.len() {
            return Err(self.error("text after END-ISO-10303-21;"));
        }
        Ok(())
    }

    /// Skips white space and comments.
    fn skip_space(&mut self) -> Result<(), String> {
        loop {
            let rest = &self.bytes()[self.at..];
            if rest.first().is_some_and(u8::is_ascii_whitespace) {
                self.at += 1;
            } else if rest.starts_with(b"/*") {
                match self.text[self.at + 2..].find("*/") {
                    Some(end) => self.at += end + 4,
                    None => {
                        return Err(self
                            .error("unterminated comment /* …: the file ends in it (truncated?)"));
                    }
                }
            } else {
                return Ok(());
            }
        }
    }

    /// The next byte after white space, not consumed.
    fn peek(&mut self) -> Result<Option<u8>, String> {
        self.skip_space()?;
        Ok(self.bytes().get(self.at).copied())
    }

    fn expect(&mut self, b: u8) -> Result<(), String> {
        if self.peek()? == Some(b) {
            self.at += 1;
            Ok(())
        } else {
            Err(self.error(&format!("expected '{}', found {}", b as char, self.found())))
        }
    }

    /// A keyword (letters, digits, `_`, `-`, starting with a letter, `_` or `!`).
    fn keyword(&mut self) -> Result<&'a str, String> {
        self.skip_space()?;
        let start = self.at;
        let b = self.bytes();
        if !b
            .get(start)
            .is_some_and(|&c| c.is_ascii_alphabetic() || c == b'_' || c == b'!')
        {
            return Err(self.error(&format!("expected a keyword, found {}", self.found())));
        }
        let len = b[start + 1..]
            .iter()
            .take_while(|&&c| c.is_ascii_alphanumeric() || c == b'_' || c == b'-')
            .count();
        self.at = start + 1 + len;
        Ok(&self.text[start..self.at])
    }

    fn word(&mut self, word: &str) -> Result<(), String> {
        let at = self.at;
        match self.keyword() {
            Ok(w) if w == word => Ok(()),
            _ => {
                self.at = at;
                self.skip_space()?;
                Err(self.error(&format!("expected {word}, found {}", self.found())))
            }
        }
    }

    /// `;` (or `(…);`) after DATA, the records, and ENDSEC;.
    fn data_section(&mut self, records: &mut Records<'a>) -> Result<(), String> {
        if self.peek()? == Some(b'(') {
            self.at += 1;
            self.params(1)?;
        }
        self.expect(b';')?;
        loop {
            match self.peek()? {
                Some(b'#') => self.record(records)?,
                _ => {
                    let at = self.at;
                    if self.keyword().ok() == Some("ENDSEC") {
                        return self.expect(b';');
                    }
                    self.at = at;
                    return Err(self.error(&format!(
                        "expected a record #n = …; or ENDSEC, found {}",
                        self.found()
                    )));
                }
            }
        }
    }

    /// `#n = entity;`, its syntax checked, recorded in `records`.
    fn record(&mut self, records: &mut Records<'a>) -> Result<(), String> {
        self.at += 1;
        let id = self.number_after_hash()?;
        self.expect(b'=')?;
        self.skip_space()?;
        let at = self.at;
        let entity = self.entity().map_err(|e| format!("#{id}: {e}"))?;
        let name = match &entity {
            Entity::Simple(s) => &self.text[at..at + s.name.len()],
            Entity::Complex(_) => "",
        };
        self.expect(b';').map_err(|e| format!("#{id}: {e}"))?;
        if records.insert(id, RecordAt { at, name }).is_some() {
            return Err(self.error(&format!("#{id} is defined twice")));
        }
        Ok(())
    }

    /// The digits of `#n` (the `#` already read).
    fn number_after_hash(&mut self) -> Result<u64, String> {
        let start = self.at;
        let len = self.bytes()[start..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        self.at += len;
        self.text[start..self.at].parse().map_err(|_| {
            self.at = start;
            self.error(&format!(
                "expected an entity number after '#', found {}",
                self.found()
            ))
        })
    }

    /// A simple entity `NAME(…)` or a complex one `(A(…) B(…))`.
    fn entity(&mut self) -> Result<Entity, String> {
        if self.peek()? != Some(b'(') {
            return Ok(Entity::Simple(self.simple()?));
        }
        self.at += 1;
        let mut parts = Vec::new();
        while self.peek()? != Some(b')') {
            parts.push(self.simple()?);
        }
        self.at += 1;
        if parts.is_empty() {
            return Err(self.error("a complex entity with no parts"));
        }
        Ok(Entity::Complex(parts))
    }

    fn simple(&mut self) -> Result<Simple, String> {
        let name = self.keyword()?.to_string();
        self.expect(b'(')?;
        let args = self.params(1)?;
        Ok(Simple { name, args })
    }

    /// The values of a list up to its `)` (the `(` already read).
    fn params(&mut self, depth: usize) -> Result<Vec<Parameter>, String> {
        let mut out = Vec::new();
        if self.peek()? == Some(b')') {
            self.at += 1;
            return Ok(out);
        }
        loop {
            out.push(self.value(depth)?);
            match self.peek()? {
                Some(b',') => self.at += 1,
                Some(b')') => {
                    self.at += 1;
                    return Ok(out);
                }
                _ => {
                    return Err(self.error(&format!("expected ',' or ')', found {}", self.found())));
                }
            }
        }
    }

    fn value(&mut self, depth: usize) -> Result<Parameter, String> {
        if depth > MAX_DEPTH {
            return Err(self.error(&format!("values nested deeper than {MAX_DEPTH}")));
        }
        let b = self.peek()?.ok_or_else(|| {
            self.error("expected a value, found the end of the file (truncated?)")
        })?;
        match b {
            b'$' | b'*' => {
                self.at += 1;
                Ok(if b == b'$' {
                    Parameter::Null
                } else {
                    Parameter::Derived
                })
            }
            b'#' => {
                self.at += 1;
                Ok(Parameter::Ref(self.number_after_hash()?))
            }
            b'\'' => self.string(),
            b'.' => self.enumeration(),
            b'(' => {
                self.at += 1;
                Ok(Parameter::List(self.params(depth + 1)?))
            }
            b'"' => Err(self.error("a binary literal (pulleygen writes none)")),
            b'+' | b'-' | b'0'..=b'9' => self.number(),
            b'A'..=b'Z' | b'a'..=b'z' | b'_' | b'!' => {
                let name = self.keyword()?.to_string();
                self.expect(b'(')?;
                let inner = self.value(depth + 1)?;
                self.expect(b')')?;
                Ok(Parameter::Typed(name, Box::new(inner)))
            }
            _ => Err(self.error(&format!("expected a value, found {}", self.found()))),
        }
    }

    fn string(&mut self) -> Result<Parameter, String> {
        let start = self.at;
        let mut s = String::new();
        let mut rest = &self.text[start + 1..];
        loop {
            let Some(end) = rest.find('\'') else {
                self.at = start;
                return Err(self.error("unterminated string: the file ends in it (truncated?)"));
            };
            s.push_str(&rest[..end]);
            rest = &rest[end + 1..];
            if let Some(tail) = rest.strip_prefix('\'') {
                s.push('\'');
                rest = tail;
            } else {
                self.at = self.text.len() - rest.len();
                return Ok(Parameter::Str(s));
            }
        }
    }

    fn enumeration(&mut self) -> Result<Parameter, String> {
        let start = self.at + 1;
        let b = self.bytes();
        let len = b[start..]
            .iter()
            .take_while(|&&c| c.is_ascii_alphanumeric() || c == b'_')
            .count();
        if len == 0 || b.get(start + len) != Some(&b'.') {
            return Err(self.error("expected an enumeration .NAME."));
        }
        self.at = start + len + 1;
        Ok(Parameter::Enum(self.text[start..start + len].to_string()))
    }

    fn number(&mut self) -> Result<Parameter, String> {
        let start = self.at;
        let b = self.bytes();
        let mut end = start + usize::from(matches!(b[start], b'+' | b'-'));
        let digits = |from: usize| b[from..].iter().take_while(|c| c.is_ascii_digit()).count();
        let whole = digits(end);
        end += whole;
        let real = b.get(end) == Some(&b'.');
        if real {
            end += 1 + digits(end + 1);
            if matches!(b.get(end), Some(b'E' | b'e')) {
                let sign = usize::from(matches!(b.get(end + 1), Some(b'+' | b'-')));
                let exp = digits(end + 1 + sign);
                if exp == 0 {
                    return Err(self.error("a real with an empty exponent"));
                }
                end += 1 + sign + exp;
            }
        }
        let text = &self.text[start..end];
        self.at = end;
        if whole == 0 {
            self.at = start;
            return Err(self.error(&format!("expected a number, found {}", self.found())));
        }
        let bad = |c: &Self| c.error(&format!("{text} is not a number"));
        if real {
            let v: f64 = text.parse().map_err(|_| bad(self))?;
            if !v.is_finite() {
                return Err(bad(self));
            }
            Ok(Parameter::Real(v))
        } else {
            text.parse().map(Parameter::Int).map_err(|_| bad(self))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(data: &str) -> String {
        format!(
            "ISO-10303-21;\nHEADER;\nFILE_NAME('a.step','',(''),(''),'','','');\nENDSEC;\nDATA;\n{data}ENDSEC;\nEND-ISO-10303-21;\n"
        )
    }

    #[test]
    fn reads_every_kind_of_value() {
        let text = file(
            "#1=CARTESIAN_POINT('it''s',(-1.25,2.,1.E-07));\n/* a comment */\n\
             #2=ORIENTED_EDGE('',*,*,#1,.T.);\n#3=X($,(( )),7,LENGTH_MEASURE(1.5));\n\
             #4=(NAMED_UNIT(*) SI_UNIT($,.RADIAN.));\n",
        );
        let x = Exchange::parse(&text).expect("parse");
        let Some(Ok(Entity::Simple(p))) = x.entity(1) else {
            panic!("#1")
        };
        assert_eq!(p.name, "CARTESIAN_POINT");
        assert_eq!(p.args[0], Parameter::Str("it's".into()));
        assert_eq!(
            p.args[1],
            Parameter::List(vec![
                Parameter::Real(-1.25),
                Parameter::Real(2.0),
                Parameter::Real(1e-7)
            ])
        );
        let Some(Ok(Entity::Simple(e))) = x.entity(2) else {
            panic!("#2")
        };
        assert_eq!(e.args[1], Parameter::Derived);
        assert_eq!(e.args[3], Parameter::Ref(1));
        assert_eq!(e.args[4], Parameter::Enum("T".into()));
        let Some(Ok(Entity::Simple(t))) = x.entity(3) else {
            panic!("#3")
        };
        assert_eq!(t.args[0], Parameter::Null);
        assert_eq!(t.args[1], Parameter::List(vec![Parameter::List(vec![])]));
        assert_eq!(t.args[2], Parameter::Int(7));
        assert_eq!(
            t.args[3],
            Parameter::Typed("LENGTH_MEASURE".into(), Box::new(Parameter::Real(1.5)))
        );
        assert!(matches!(x.entity(4), Some(Ok(Entity::Complex(p))) if p.len() == 2));
        assert!(x.entity(5).is_none());
        assert_eq!(x.named("ORIENTED_EDGE"), vec![2]);
    }

    /// Each malformed text fails with a message containing the needle.
    #[test]
    fn malformed_texts_are_located() {
        let good = file("#1=A(1.,'x');\n");
        let cases = [
            (good[..good.len() / 2].to_string(), "truncated"),
            (good.replace("1.,", "1.,,"), "#1: line 6: expected a value"),
            (good.replace("'x'", "'x"), "#1: line 6: unterminated string"),
            (good.replace(");", ";"), "expected ',' or ')'"),
            (good.replace("#1=", "#1=A(#2);\n#1="), "#1 is defined twice"),
            (good.replace("#1=", "#="), "expected an entity number"),
            (good.replace("1.,", "1.E,"), "empty exponent"),
            (good.replace("DATA;", "DATA"), "expected ';'"),
            (
                good.replace("ENDSEC;\nEND", "END"),
                "or ENDSEC, found \"END-ISO",
            ),
            (good.clone() + "x", "text after END-ISO-10303-21;"),
            (good.replace("1.,", &"(".repeat(40)), "nested deeper"),
            (good.replace("1.,", "/* 1.,"), "unterminated comment"),
        ];
        for (text, needle) in cases {
            let e = Exchange::parse(&text).expect_err(needle);
            assert!(e.contains(needle), "{needle:?} not in {e:?}");
        }
    }
}
