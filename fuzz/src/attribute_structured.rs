//! The attribute validator on structured input: chains of every joint kind
//! with numbers, fields and arithmetic in every key, wrong lengths, unknown
//! keys, scalars and snapping, written out as a struct and expanded.

use std::fmt::Write;

use arbitrary::Arbitrary;

use super::common;

#[derive(Arbitrary, Debug)]
enum Value {
    Int(i16),
    Float(f64),
    Field(bool),
    Unknown,
    Neg(Box<Value>),
    Add(Box<Value>, Box<Value>),
    Sub(Box<Value>, Box<Value>),
    Mul(Box<Value>, Box<Value>),
    Div(Box<Value>, Box<Value>),
}

impl Value {
    fn write(&self, out: &mut String, depth: usize) {
        if depth > 6 {
            out.push('1');
            return;
        }
        let binary = |out: &mut String, a: &Value, op: &str, b: &Value| {
            out.push('(');
            a.write(out, depth + 1);
            out.push_str(op);
            b.write(out, depth + 1);
            out.push(')');
        };
        match self {
            Value::Int(value) => write!(out, "{value}").unwrap(),
            // Literals are finite: non-finite bits become the largest.
            Value::Float(value) if value.is_finite() => write!(out, "{value:e}").unwrap(),
            Value::Float(_) => out.push_str("1.7976931348623157e308"),
            Value::Field(first) => out.push_str(if *first { "l1" } else { "l2" }),
            Value::Unknown => out.push_str("l9"),
            Value::Neg(a) => {
                out.push('-');
                a.write(out, depth + 1);
            }
            Value::Add(a, b) => binary(out, a, " + ", b),
            Value::Sub(a, b) => binary(out, a, " - ", b),
            Value::Mul(a, b) => binary(out, a, " * ", b),
            Value::Div(a, b) => binary(out, a, " / ", b),
        }
    }
}

#[derive(Arbitrary, Debug)]
struct Array(Vec<Value>);

impl Array {
    fn write(&self, out: &mut String) {
        out.push('[');
        for (index, value) in self.0.iter().take(5).enumerate() {
            if index > 0 {
                out.push_str(", ");
            }
            value.write(out, 0);
        }
        out.push(']');
    }
}

#[derive(Arbitrary, Debug)]
enum Kind {
    Revolute,
    Prismatic,
    Helical,
    Other,
}

#[derive(Arbitrary, Debug)]
struct Joint {
    kind: Kind,
    keys: Vec<(u8, Array)>,
    pitch: Option<Value>,
    name: Option<u8>,
}

#[derive(Arbitrary, Debug)]
pub struct Chain {
    joints: Vec<Joint>,
    g0: Option<(Array, Array, Array, Array)>,
    scalar: Option<u8>,
    snap: Option<Value>,
    normalize_axes: bool,
    f32_fields: bool,
}

const KEYS: [&str; 6] = ["omega", "q", "v", "limits", "axis", "omega"];

impl Chain {
    fn source(&self) -> String {
        let mut out = String::from("#[derive(Kinematics)]\n#[chain(\n");
        if let Some(scalar) = self.scalar {
            let name = ["f32", "f64", "f16"][usize::from(scalar % 3)];
            writeln!(out, "    scalar = {name},").unwrap();
        }
        if let Some(snap) = &self.snap {
            out.push_str("    snap = ");
            snap.write(&mut out, 0);
            out.push_str(",\n");
        }
        if self.normalize_axes {
            out.push_str("    normalize_axes,\n");
        }
        for joint in self.joints.iter().take(8) {
            let kind = match joint.kind {
                Kind::Revolute => "revolute",
                Kind::Prismatic => "prismatic",
                Kind::Helical => "helical",
                Kind::Other => "spherical",
            };
            write!(out, "    {kind}(").unwrap();
            for (key, array) in joint.keys.iter().take(5) {
                write!(out, "{} = ", KEYS[usize::from(key % 6)]).unwrap();
                array.write(&mut out);
                out.push_str(", ");
            }
            if let Some(pitch) = &joint.pitch {
                out.push_str("pitch = ");
                pitch.write(&mut out, 0);
                out.push_str(", ");
            }
            if let Some(name) = joint.name {
                write!(out, "name = \"j{name}\", ").unwrap();
            }
            out.push_str("),\n");
        }
        if let Some((r0, r1, r2, p)) = &self.g0 {
            out.push_str("    g0(rotation = [");
            for row in [r0, r1, r2] {
                row.write(&mut out);
                out.push_str(", ");
            }
            out.push_str("], p = ");
            p.write(&mut out);
            out.push_str("),\n");
        }
        let field = if self.f32_fields { "f32" } else { "f64" };
        write!(out, ")]\nstruct Arm {{ l1: {field}, l2: {field} }}\n").unwrap();
        out
    }
}

/// The target's body: the `Chain` libFuzzer's bytes decode to.
pub fn run(chain: Chain) {
    let source = chain.source();
    let tokens: proc_macro2::TokenStream = source.parse().expect("the generator writes tokens");
    let input: syn::DeriveInput = syn::parse2(tokens).expect("the generator writes a struct");
    common::check_derive(&input);
}
