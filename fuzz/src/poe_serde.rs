//! `PoeChain`, `Joint` and `Se3` deserialization from arbitrary JSON and
//! TOML. What deserializes must serialize and read back (a chain that reads
//! is valid, so its numbers are finite and its JSON has no `null`).

use screwgen::{Joint, PoeChain, Se3};

fn json_round_trip<T>(data: &[u8])
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    if let Ok(value) = serde_json::from_slice::<T>(data) {
        let text = serde_json::to_string(&value).expect("a value that read serializes");
        if let Err(error) = serde_json::from_str::<T>(&text) {
            panic!("{text} does not read back: {error}");
        }
    }
}

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
    json_round_trip::<PoeChain<f64, 3>>(data);
    json_round_trip::<PoeChain<f32, 1>>(data);
    json_round_trip::<Joint<f64>>(data);
    json_round_trip::<Se3<f64>>(data);
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(chain) = toml::from_str::<PoeChain<f64, 2>>(text) {
        let written = toml::to_string(&chain).expect("a chain that read serializes");
        if let Err(error) = toml::from_str::<PoeChain<f64, 2>>(&written) {
            panic!("{written} does not read back: {error}");
        }
    }
}
