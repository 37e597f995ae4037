//! The unit expression grammar over the atoms of the table:
//!
//! ```text
//! expr    := ["/"] term (("*" | "·" | "⋅" | "•" | "/") term)*      a leading "/" means "1/"
//! term    := "√" term | factor
//! factor  := primary [exponent]
//! primary := atom | "1" | "(" expr ")" | "sqrt" "(" expr ")"
//! exponent:= "^" ["("] ["-"|"+"] digits ["/2" | ".5" | ".0"] [")"]  |  superscripts "⁻¹²³…"
//!          |  digits written right after an atom or ")" ("m/s2", as the standard's text has them)
//! ```
//! Exponents are whole or half. Whitespace between tokens is ignored; two atoms need an operator
//! between them. The tree keeps the writer's parentheses, so its canonical spelling (`print`) is a
//! stable function of how the unit was written.

use super::error::UnitError;
use super::table;

/// Longest unit text accepted (a unit is a few dozen characters; this bounds the work on bad input).
const MAX_LEN: usize = 256;
/// Most operators and nesting levels in one unit expression (bounds the recursion on bad input).
const MAX_NODES: usize = 64;
/// Largest exponent magnitude, in half-units.
const MAX_EXPONENT_HALVES: i32 = 24;

/// A parsed unit expression.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Node {
    One,
    Atom(usize),
    Paren(Box<Node>),
    Mul(Box<Node>, Box<Node>),
    Div(Box<Node>, Box<Node>),
    /// Raised to `halves / 2`.
    Pow(Box<Node>, i32),
    Sqrt(Box<Node>),
}

/// Parses a unit expression.
pub(crate) fn parse(text: &str) -> Result<Node, UnitError> {
    let syntax = |reason: &str| UnitError::Syntax {
        found: text.to_string(),
        reason: reason.to_string(),
    };
    if text.len() > MAX_LEN {
        return Err(syntax("it is too long"));
    }
    let mut p = Parser {
        text,
        chars: text.chars().collect(),
        pos: 0,
        nodes: 0,
    };
    p.skip_ws();
    if p.at_end() {
        return Err(syntax("it is empty"));
    }
    let node = p.expr()?;
    p.skip_ws();
    match p.peek() {
        None => Ok(node),
        Some(')') => Err(syntax("a \")\" has no matching \"(\"")),
        Some(c) if starts_primary(c) => {
            Err(syntax("two units need an operator between them (* or /)"))
        }
        Some(c) => Err(p.unexpected(c)),
    }
}

fn is_word_char(c: char) -> bool {
    c.is_ascii_alphabetic() || matches!(c, 'µ' | 'μ' | '°' | 'º' | 'Ω' | 'Ω' | '℃')
}

/// Symbols that are atoms on their own.
fn is_symbol_atom(c: char) -> bool {
    matches!(c, '%' | '″' | '"' | '′' | '\'' | '”')
}

fn starts_primary(c: char) -> bool {
    is_word_char(c) || is_symbol_atom(c) || c == '(' || c == '1' || c == '√'
}

fn superscript_digit(c: char) -> Option<i32> {
    match c {
        '⁰' => Some(0),
        '¹' => Some(1),
        '²' => Some(2),
        '³' => Some(3),
        '⁴' => Some(4),
        '⁵' => Some(5),
        '⁶' => Some(6),
        '⁷' => Some(7),
        '⁸' => Some(8),
        '⁹' => Some(9),
        _ => None,
    }
}

struct Parser<'a> {
    text: &'a str,
    chars: Vec<char>,
    pos: usize,
    nodes: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn peek_at(&self, offset: usize) -> Option<char> {
        self.chars.get(self.pos + offset).copied()
    }

    fn at_end(&self) -> bool {
        self.pos >= self.chars.len()
    }

    fn skip_ws(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn syntax(&self, reason: impl Into<String>) -> UnitError {
        UnitError::Syntax {
            found: self.text.to_string(),
            reason: reason.into(),
        }
    }

    fn unexpected(&self, c: char) -> UnitError {
        self.syntax(format!("unexpected \"{c}\""))
    }

    /// Counts one more node, refusing expressions too large to be a unit.
    fn grow(&mut self) -> Result<(), UnitError> {
        self.nodes += 1;
        if self.nodes > MAX_NODES {
            Err(self.syntax("it is too complex"))
        } else {
            Ok(())
        }
    }

    fn expr(&mut self) -> Result<Node, UnitError> {
        self.skip_ws();
        let mut left = if self.peek() == Some('/') {
            Node::One
        } else {
            self.term()?
        };
        loop {
            self.skip_ws();
            let division = match self.peek() {
                Some('*' | '·' | '⋅' | '•') => false,
                Some('/') => true,
                _ => return Ok(left),
            };
            self.pos += 1;
            self.grow()?;
            let right = self.term()?;
            left = if division {
                Node::Div(Box::new(left), Box::new(right))
            } else {
                Node::Mul(Box::new(left), Box::new(right))
            };
        }
    }

    fn term(&mut self) -> Result<Node, UnitError> {
        self.skip_ws();
        if self.peek() == Some('√') {
            self.pos += 1;
            self.grow()?;
            let inner = self.term()?;
            return Ok(Node::Sqrt(Box::new(inner)));
        }
        self.factor()
    }

    fn factor(&mut self) -> Result<Node, UnitError> {
        let (primary, attached_digits) = self.primary()?;
        let start = self.pos;
        self.skip_ws();
        let halves = match self.peek() {
            Some('^') => {
                self.pos += 1;
                Some(self.caret_exponent()?)
            }
            Some(c) if c == '⁻' || superscript_digit(c).is_some() => {
                Some(self.superscript_exponent()?)
            }
            Some(c) if attached_digits && c.is_ascii_digit() && self.pos == start => {
                Some(self.digits()?.saturating_mul(2))
            }
            _ => {
                self.pos = start;
                None
            }
        };
        match halves {
            None => Ok(primary),
            Some(0) => Err(self.syntax("an exponent of 0 is not a unit")),
            Some(h) if h.abs() > MAX_EXPONENT_HALVES => {
                Err(self.syntax("the exponent is too large"))
            }
            Some(h) => {
                self.grow()?;
                Ok(Node::Pow(Box::new(primary), h))
            }
        }
    }

    /// A primary, and whether digits written right after it are an exponent ("s2", "(m/s2)2").
    fn primary(&mut self) -> Result<(Node, bool), UnitError> {
        self.skip_ws();
        let Some(c) = self.peek() else {
            return Err(self.syntax("a unit is missing at the end"));
        };
        if c == '(' {
            self.pos += 1;
            self.grow()?;
            let inner = self.expr()?;
            self.expect_close()?;
            return Ok((Node::Paren(Box::new(inner)), true));
        }
        if c == '1' {
            self.pos += 1;
            if self.peek().is_some_and(|d| d.is_ascii_digit() || d == '.') {
                return Err(self.syntax("a number other than 1 cannot be part of a unit"));
            }
            return Ok((Node::One, false));
        }
        if c.is_ascii_digit() || c == '.' {
            return Err(self.syntax("a number other than 1 cannot be part of a unit"));
        }
        if is_symbol_atom(c) {
            self.pos += 1;
            let spelling = if c == '\'' && self.peek() == Some('\'') {
                self.pos += 1;
                "''".to_string()
            } else {
                c.to_string()
            };
            return self.atom(&spelling).map(|n| (n, true));
        }
        if is_word_char(c) {
            let begin = self.pos;
            while self.peek().is_some_and(is_word_char) {
                self.pos += 1;
            }
            let mut word: String = self.chars[begin..self.pos].iter().collect();
            if word == "sqrt" {
                self.skip_ws();
                if self.peek() != Some('(') {
                    return Err(self.syntax("sqrt needs parentheses: sqrt(Hz)"));
                }
                self.pos += 1;
                self.grow()?;
                let inner = self.expr()?;
                self.expect_close()?;
                return Ok((Node::Sqrt(Box::new(inner)), true));
            }
            if table::takes_material_suffix(&word) && self.rest_starts_with("(Si)") {
                self.pos += 4;
                word.push_str("(Si)");
            }
            return self.atom(&word).map(|n| (n, true));
        }
        Err(self.unexpected(c))
    }

    fn rest_starts_with(&self, s: &str) -> bool {
        s.chars()
            .enumerate()
            .all(|(i, c)| self.peek_at(i) == Some(c))
    }

    fn atom(&self, spelling: &str) -> Result<Node, UnitError> {
        match table::lookup(spelling) {
            Some(i) => Ok(Node::Atom(i)),
            None => Err(UnitError::Unknown {
                found: spelling.to_string(),
                suggestion: table::HINTS
                    .iter()
                    .find(|(word, _)| *word == spelling)
                    .map(|(_, meant)| (*meant).to_string())
                    .or_else(|| crate::suggest::closest_answer(spelling, table::spellings())),
            }),
        }
    }

    fn expect_close(&mut self) -> Result<(), UnitError> {
        self.skip_ws();
        match self.peek() {
            Some(')') => {
                self.pos += 1;
                Ok(())
            }
            None => Err(self.syntax("a \"(\" is not closed")),
            Some(c) => Err(self.unexpected(c)),
        }
    }

    fn digits(&mut self) -> Result<i32, UnitError> {
        let begin = self.pos;
        let mut n: i32 = 0;
        while let Some(d) = self.peek().and_then(|c| c.to_digit(10)) {
            self.pos += 1;
            n = n.saturating_mul(10).saturating_add(d as i32);
        }
        if self.pos == begin {
            return Err(self.syntax("an exponent needs digits"));
        }
        Ok(n)
    }

    /// After "^": "2", "-1", "1/2", "-1/2", "0.5", "(-1/2)".
    fn caret_exponent(&mut self) -> Result<i32, UnitError> {
        self.skip_ws();
        let parenthesized = self.peek() == Some('(');
        if parenthesized {
            self.pos += 1;
            self.skip_ws();
        }
        let sign = match self.peek() {
            Some('-' | '−') => {
                self.pos += 1;
                -1
            }
            Some('+') => {
                self.pos += 1;
                1
            }
            _ => 1,
        };
        let n = self.digits()?;
        let halves =
            if self.peek() == Some('/') && self.peek_at(1).is_some_and(|c| c.is_ascii_digit()) {
                self.pos += 1;
                match self.digits()? {
                    2 => n,
                    1 => n.saturating_mul(2),
                    _ => return Err(self.syntax("exponents must be whole or half")),
                }
            } else if self.peek() == Some('.') {
                self.pos += 1;
                let frac_begin = self.pos;
                let frac = self.digits()?;
                let frac_len = self.pos - frac_begin;
                match (frac, frac_len) {
                    (0, _) => n.saturating_mul(2),
                    (5, 1) => n.saturating_mul(2).saturating_add(1),
                    _ => return Err(self.syntax("exponents must be whole or half")),
                }
            } else {
                n.saturating_mul(2)
            };
        if parenthesized {
            self.expect_close()?;
        }
        Ok(sign * halves)
    }

    fn superscript_exponent(&mut self) -> Result<i32, UnitError> {
        let sign = if self.peek() == Some('⁻') {
            self.pos += 1;
            -1
        } else {
            1
        };
        let mut n: i32 = 0;
        let begin = self.pos;
        while let Some(d) = self.peek().and_then(superscript_digit) {
            self.pos += 1;
            n = n.saturating_mul(10).saturating_add(d);
        }
        if self.pos == begin {
            return Err(self.syntax("an exponent needs digits"));
        }
        Ok(sign * n.saturating_mul(2))
    }
}
