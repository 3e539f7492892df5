//! codegen's modules form a DAG: outside test code, no chain of `crate::`
//! paths between its top-level modules (`parse`, `validate`, `symbolic`,
//! `emit`, ...) leads back to where it started, so each stage can be read
//! knowing only the stages below it (parse → validate → symbolic → emit).
//!
//! Each file of `src/` belongs to the top-level module it is in
//! (`src/symbolic/tree.rs` to `symbolic`); the crate root (`lib.rs`, which
//! runs the stages) and the binaries are outside the graph. Items under
//! `#[cfg(test)]` are skipped.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

use proc_macro2::{TokenStream, TokenTree};
use quote::ToTokens;

/// The module a `crate::` path names first, for every such path in
/// `tokens` (`crate::{a, b::c}` names `a` and `b`).
fn crate_paths(tokens: TokenStream, out: &mut BTreeSet<String>) {
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    for (i, tree) in trees.iter().enumerate() {
        match tree {
            TokenTree::Group(group) => crate_paths(group.stream(), out),
            TokenTree::Ident(ident) if ident == "crate" => {
                let colons = trees.get(i + 1..i + 3).is_some_and(|pair| {
                    pair.iter()
                        .all(|t| matches!(t, TokenTree::Punct(p) if p.as_char() == ':'))
                });
                if !colons {
                    continue;
                }
                match trees.get(i + 3) {
                    Some(TokenTree::Ident(module)) => {
                        out.insert(module.to_string());
                    }
                    Some(TokenTree::Group(group)) => {
                        let mut first = true;
                        for inner in group.stream() {
                            match &inner {
                                TokenTree::Ident(module) if first => {
                                    out.insert(module.to_string());
                                    first = false;
                                }
                                TokenTree::Punct(p) if p.as_char() == ',' => first = true,
                                _ => first = false,
                            }
                        }
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
}

fn is_cfg_test(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|attr| {
        attr.path().is_ident("cfg") && attr.meta.to_token_stream().to_string().contains("test")
    })
}

/// The items of a file or an inline module, without those under
/// `#[cfg(test)]`, inline modules flattened.
fn code_items(items: Vec<syn::Item>, out: &mut Vec<syn::Item>) {
    for item in items {
        let attrs = match &item {
            syn::Item::Mod(m) => &m.attrs,
            syn::Item::Fn(f) => &f.attrs,
            syn::Item::Use(u) => &u.attrs,
            syn::Item::Impl(i) => &i.attrs,
            syn::Item::Struct(s) => &s.attrs,
            syn::Item::Enum(e) => &e.attrs,
            syn::Item::Const(c) => &c.attrs,
            syn::Item::Static(s) => &s.attrs,
            syn::Item::Trait(t) => &t.attrs,
            syn::Item::Type(t) => &t.attrs,
            _ => &Vec::new(),
        };
        if is_cfg_test(attrs) {
            continue;
        }
        match item {
            syn::Item::Mod(syn::ItemMod {
                content: Some((_, inner)),
                ..
            }) => code_items(inner, out),
            item => out.push(item),
        }
    }
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every top-level module of `src/` and the modules its code names.
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut sources = Vec::new();
    files(src, &mut sources);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in sources {
        let relative = file.strip_prefix(src).unwrap();
        let first = relative.components().next().unwrap();
        let first = first.as_os_str().to_str().unwrap();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "bin" {
            continue;
        }
        let text = fs::read_to_string(&file).unwrap();
        let parsed = syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let mut items = Vec::new();
        code_items(parsed.items, &mut items);
        let mut named = BTreeSet::new();
        for item in items {
            crate_paths(item.to_token_stream(), &mut named);
        }
        named.remove(&module);
        graph.entry(module).or_default().extend(named);
    }
    graph
}

/// A cycle of `graph`, if it has one (depth-first search).
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(start) = stack.iter().position(|n| n == node) {
            let mut cycle = stack[start..].to_vec();
            cycle.push(node.to_string());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        stack.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(cycle) = visit(next, graph, stack, done) {
                return Some(cycle);
            }
        }
        stack.pop();
        done.insert(node.to_string());
        None
    }
    let mut done = BTreeSet::new();
    for node in graph.keys() {
        if let Some(cycle) = visit(node, graph, &mut Vec::new(), &mut done) {
            return Some(cycle);
        }
    }
    None
}

#[test]
fn codegens_modules_form_no_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = module_graph(&src);
    assert!(
        graph.len() >= 10 && graph.values().map(BTreeSet::len).sum::<usize>() >= 15,
        "only {} modules and their edges found: is the scan broken? {graph:?}",
        graph.len()
    );
    if let Some(cycle) = find_cycle(&graph) {
        panic!(
            "codegen's modules form a cycle: {}\nthe graph: {graph:#?}",
            cycle.join(" → ")
        );
    }
}

#[test]
fn the_scan_sees_paths_and_skips_tests() {
    let file: syn::File = syn::parse_quote! {
        use crate::{emit::Emitter, model};
        fn f() { crate::validate::snap(1.0); }
        #[cfg(test)]
        mod tests { use crate::parse; }
        mod inline { use crate::symbolic::graph::Graph; }
    };
    let mut items = Vec::new();
    code_items(file.items, &mut items);
    let mut named = BTreeSet::new();
    for item in items {
        crate_paths(item.to_token_stream(), &mut named);
    }
    let named: Vec<&str> = named.iter().map(String::as_str).collect();
    assert_eq!(named, ["emit", "model", "symbolic", "validate"]);
    let cyclic = BTreeMap::from([
        ("a".to_string(), BTreeSet::from(["b".to_string()])),
        ("b".to_string(), BTreeSet::from(["a".to_string()])),
    ]);
    assert_eq!(find_cycle(&cyclic).unwrap(), ["a", "b", "a"]);
}
