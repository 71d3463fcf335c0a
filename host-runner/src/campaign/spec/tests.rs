use super::*;

fn spec(params: &str) -> Result<CampaignSpec, SpecError> {
    CampaignSpec::from_toml_str(
        &format!("name = \"t\"\nvoyages = 10\n{params}"),
        "test",
        None,
    )
}

fn field_of(e: SpecError) -> String {
    match e {
        SpecError::Invalid { field, .. } => field,
        other => panic!("not an Invalid error: {other}"),
    }
}

#[test]
fn the_embedded_default_parses_and_samples() {
    let s = CampaignSpec::default_spec().unwrap();
    assert_eq!(s.scenario, "default");
    assert!(
        s.params
            .iter()
            .any(|p| p.key.as_str() == "current.speed_mps")
    );
    assert!(s.params.iter().any(|p| p.key.as_str() == "ship.scale.n_r"));
    let v = s.sample(3).unwrap();
    let sc = s.scenario_of(&v, &ShipCache::default()).unwrap();
    assert!((0.0..1.5).contains(&sc.current.speed_mps));
    assert_eq!(sc.ship_scale.len(), 15);
}

#[test]
fn errors_name_the_field() {
    let cases = [
        (
            "[[param]]\nkey = \"current.speed_mps\"\ndist = \"uniform\"\nmin = 1.0",
            "param[0].max",
        ),
        (
            "[[param]]\nkey = \"current.speed_mps\"\ndist = \"uniform\"\nmin = 1.0\nmax = 0.5",
            "param[0].max",
        ),
        (
            "[[param]]\nkey = \"current.speed_mps\"\ndist = \"normal\"\nmean = 1.0\nsd = -1.0",
            "param[0].sd",
        ),
        (
            "[[param]]\nkey = \"current.speed_mps\"\ndist = \"uniform\"\nmin = 0.0\nmax = 1.0\nsd = 2.0",
            "param[0].sd",
        ),
        (
            "[[param]]\nkey = \"current..speed\"\ndist = \"seed\"",
            "param[0].key",
        ),
        (
            "[[param]]\nkey = \"initial.heading_deg\"\ndist = \"normal\"\nmean = 0.0\nsd = 5.0\nrelative = \"offset\"",
            "param[0].relative",
        ),
        (
            "[[param]]\nkey = \"ship.name\"\ndist = \"choice\"\nvalues = [\"b573\"]\nrelative = \"factor\"",
            "param[0].relative",
        ),
        (
            "[[param]]\nkey = \"current.speed_mps\"\ndist = \"fixed\"\nvalue = 1.0\n[[param]]\nkey = \"current.speed_mps\"\ndist = \"fixed\"\nvalue = 0.5",
            "param[1].key",
        ),
        ("voyages = 0", "voyages"),
    ];
    for (text, field) in cases {
        let e = if text.starts_with("voyages") {
            CampaignSpec::from_toml_str(text, "test", None).unwrap_err()
        } else {
            spec(text).unwrap_err()
        };
        assert_eq!(field_of(e), field, "{text}");
    }
}

#[test]
fn schema_errors_name_the_key_and_line() {
    let e = spec("[[param]]\nkey = \"current.speed_mps\"\ndist = \"gaussian\"").unwrap_err();
    let text = e.to_string();
    assert!(matches!(e, SpecError::Parse { .. }), "{text}");
    assert!(
        text.contains("line 5") && text.contains("gaussian"),
        "{text}"
    );
    let e = spec("[[param]]\nkey = \"current.speed_mps\"\ndist = \"seed\"\nsigma = 1").unwrap_err();
    assert!(e.to_string().contains("sigma"), "{e}");
}

#[test]
fn a_key_the_scenario_does_not_know_is_refused_at_load() {
    let e =
        spec("[[param]]\nkey = \"current.speeed_mps\"\ndist = \"fixed\"\nvalue = 1.0").unwrap_err();
    let text = e.to_string();
    assert!(matches!(e, SpecError::Sample { index: 0, .. }), "{text}");
    assert!(text.contains("speeed_mps"), "{text}");
    let e =
        spec("[[param]]\nkey = \"ship.scale.y_vvv\"\ndist = \"fixed\"\nvalue = 1.1").unwrap_err();
    assert!(e.to_string().contains("ship.scale.y_vvv"), "{e}");
}

#[test]
fn a_bad_sample_is_reported_by_the_scenarios_own_check() {
    // A normal current speed without truncation goes negative for some voyage.
    let s = spec("[[param]]\nkey = \"current.speed_mps\"\ndist = \"normal\"\nmean = 0.2\nsd = 1.0")
        .unwrap_or_else(|e| panic!("{e}"));
    let ships = ShipCache::default();
    let bad = (0..50)
        .find_map(|i| s.scenario_of(&s.sample(i).unwrap(), &ships).err())
        .expect("some voyage draws a negative speed");
    let text = bad.to_string();
    assert!(
        text.contains("current.speed_mps") && text.contains("voyage"),
        "{text}"
    );
}

#[test]
fn draws_depend_on_seed_index_and_key_only() {
    let one =
        spec("[[param]]\nkey = \"current.speed_mps\"\ndist = \"uniform\"\nmin = 0.0\nmax = 1.5")
            .unwrap();
    let two = spec(
        "[[param]]\nkey = \"initial.north_m\"\ndist = \"normal\"\nrelative = \"offset\"\nmean = 0.0\nsd = 10.0\n[[param]]\nkey = \"current.speed_mps\"\ndist = \"uniform\"\nmin = 0.0\nmax = 1.5",
    )
    .unwrap();
    for i in [0, 1, 17, 999] {
        let a = one.sample_with_seed(5, i).unwrap();
        let b = two.sample_with_seed(5, i).unwrap();
        assert_eq!(
            a.inputs[0], b.inputs[1],
            "voyage {i}: another parameter does not move this one"
        );
        assert_eq!(a.inputs, one.sample_with_seed(5, i).unwrap().inputs);
    }
    assert_ne!(
        one.sample_with_seed(5, 0).unwrap().inputs,
        one.sample_with_seed(6, 0).unwrap().inputs
    );
}

#[test]
fn offsets_and_factors_meet_the_base_value() {
    let s = spec(
        "[[param]]\nkey = \"initial.north_m\"\ndist = \"uniform\"\nrelative = \"offset\"\nmin = -10.0\nmax = 10.0\n[[param]]\nkey = \"current.speed_mps\"\ndist = \"uniform\"\nrelative = \"factor\"\nmin = 0.5\nmax = 0.6",
    )
    .unwrap();
    for i in 0..20 {
        let v = s.sample(i).unwrap();
        let north = v.inputs[0].as_float().unwrap();
        let speed = v.inputs[1].as_float().unwrap();
        assert!((4290.0..4310.0).contains(&north), "{north}");
        assert!((0.5..0.6).contains(&speed), "{speed} (base 1.0 m/s)");
    }
}

#[test]
fn guidance_is_a_fixed_parameter() {
    let s = CampaignSpec::default_spec()
        .unwrap()
        .with_fixed(
            "autopilot.track.guidance_law",
            toml::Value::String("paper".into()),
        )
        .unwrap();
    let sc = s
        .scenario_of(&s.sample(0).unwrap(), &ShipCache::default())
        .unwrap();
    // Not the default (track control): the fixed value reached the voyage's scenario.
    assert_eq!(
        sc.autopilot.track.guidance_law,
        autopilot_core::autopilot::GuidanceLaw::Paper
    );
    let e = CampaignSpec::default_spec()
        .unwrap()
        .with_fixed(
            "autopilot.track.guidance_law",
            toml::Value::String("radar".into()),
        )
        .unwrap_err();
    assert!(
        e.to_string().contains("autopilot") && e.to_string().contains("radar"),
        "{e}"
    );
}
