//! The generated function bodies are flat (issue 27): one `let` declares
//! every temporary and assignments follow, so the number of `let`
//! statements in a body, and with it the depth of nested scopes rustc's
//! debug info gets (one per `let`; LLVM's writer recursed through them and
//! overflowed rustc's stack at 200 joints), does not grow with the chain.
//! `tests/pass/chain_of_200_joints.rs` compiles such a chain for real.

use syn::{Block, ImplItem, Item, Stmt};

/// The attribute of an `n`-joint chain with axes and points off the
/// coordinate axes (every temporary live).
fn chain(n: usize) -> syn::DeriveInput {
    let axes = [
        "[0.6, 0.8, 0]",
        "[0, 0.6, 0.8]",
        "[0.8, 0, 0.6]",
        "[0, 0, 1]",
    ];
    let joints: Vec<String> = (0..n)
        .map(|i| {
            let q = [0.1 * i as f64, 0.3 - 0.01 * i as f64, 0.05 * (i % 7) as f64];
            format!(
                "revolute(omega = {}, q = [{}, {}, {}])",
                axes[i % 4],
                q[0],
                q[1],
                q[2]
            )
        })
        .collect();
    let text = format!(
        "#[chain({}, g0(translation = [0.1, 0.2, 0.3]))] struct Long;",
        joints.join(", ")
    );
    syn::parse_str(&text).expect("a derive input")
}

/// The most `let` statements in one block of `items` (any depth), and how
/// many blocks were looked at.
fn most_lets(items: &[Item], most: &mut usize, blocks: &mut usize) {
    for item in items {
        match item {
            Item::Const(constant) => {
                if let syn::Expr::Block(block) = &*constant.expr {
                    block_lets(&block.block, most, blocks);
                }
            }
            Item::Impl(implementation) => {
                for item in &implementation.items {
                    if let ImplItem::Fn(function) = item {
                        block_lets(&function.block, most, blocks);
                    }
                }
            }
            Item::Fn(function) => block_lets(&function.block, most, blocks),
            _ => {}
        }
    }
}

fn block_lets(block: &Block, most: &mut usize, blocks: &mut usize) {
    *blocks += 1;
    let lets = block
        .stmts
        .iter()
        .filter(|stmt| matches!(stmt, Stmt::Local(_)))
        .count();
    *most = (*most).max(lets);
    let items: Vec<Item> = block
        .stmts
        .iter()
        .filter_map(|stmt| match stmt {
            Stmt::Item(item) => Some(item.clone()),
            _ => None,
        })
        .collect();
    most_lets(&items, most, blocks);
}

fn lets_of(n: usize) -> (usize, usize) {
    let tokens = screwgen_codegen::derive_kinematics(&chain(n));
    let file: syn::File = syn::parse2(tokens).expect("the expansion is valid Rust");
    let (mut most, mut blocks) = (0, 0);
    most_lets(&file.items, &mut most, &mut blocks);
    (most, blocks)
}

#[test]
fn bodies_have_a_few_lets_whatever_the_chain_length() {
    let (small, small_blocks) = lets_of(6);
    let (large, large_blocks) = lets_of(40);
    // Found the functions (forward kinematics, the Jacobians, the lanes...).
    assert!(
        small_blocks > 10 && large_blocks > 10,
        "{small_blocks}, {large_blocks}"
    );
    // θ, the declaration, and a few the expansion writes around the body.
    assert!(large <= 6, "{large} lets in one body");
    assert_eq!(large, small);
}
