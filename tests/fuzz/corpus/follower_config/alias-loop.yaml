control: &c {roll: *c}
