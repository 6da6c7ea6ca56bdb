use lightcore::{Fx, LightModel, Vec3};
use lightcore_host_tests::domain::{light_case, Model};
use lightcore_host_tests::measure::light_errors;
use lightcore_host_tests::reference;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
fn main() {
    for model in [Model::Spot, Model::DirectionalSpot] {
        let s = light_case(model);
        let mut r = TestRunner::deterministic();
        let mut worst = (0.0, None);
        for _ in 0..20000 {
            let (l, x) = s.new_tree(&mut r).unwrap().current();
            let (_, e) = light_errors::<f32>(&l, x);
            if e > worst.0 {
                worst = (e, Some((l, x)));
            }
        }
        let (l, x) = worst.1.unwrap();
        println!("{:?} err {:e}\n {:?} x={:?}", model, worst.0, l, x);
        let core = l.build::<f32>().unwrap().illuminate(Vec3::from_f32(x));
        println!(
            " core {:?}\n ref {:?}",
            core,
            reference::illuminate(&l, reference::wide(x))
        );
        let _ = l.build::<Fx>();
    }
}
