//! ROS maps: the input is the YAML text, a zero byte, then the image bytes (without a
//! zero byte, the YAML is the example's and the input is the image). No panic;
//! accepted maps' regions cover exactly the blocked cells (area in square metres).
#![no_main]

use libfuzzer_sys::fuzz_target;

const YAML: &str = "image: room.pgm\nresolution: 0.1\norigin: [-2.0, -1.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

fuzz_target!(|data: &[u8]| {
    let (yaml, image) = match data.iter().position(|&b| b == 0) {
        Some(i) => (
            String::from_utf8_lossy(&data[..i]).into_owned(),
            &data[i + 1..],
        ),
        None => (YAML.to_string(), data),
    };
    let _ = rcpso_formats::image_path(&yaml);
    let Ok(map) = rcpso_formats::parse_ros_map(&yaml, image) else {
        return;
    };
    let r = map.yaml().resolution;
    let area: f64 = map.regions().iter().map(|g| g.area()).sum();
    let cells = map.grid().blocked_count() as f64 * r * r;
    assert!(
        (area - cells).abs() <= 1e-9 * cells.max(1.0),
        "{area} vs {cells}"
    );
});
