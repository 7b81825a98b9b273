use phugoid_core::*;
fn main() {
    let m = Model::paper();
    let a = Analysis::new(&m).unwrap();
    println!("exact {:?}", a.exact.phugoid);
    for ap in &a.approximations {
        println!("{} {:?}", ap.method, ap.result);
    }
    println!("{:?} {:?}", a.ratios, a.damping_per_second());
    println!("{:?}", a.exact.eigenvalues);
}
