"""The closed loop: pose -> query -> BEV -> WGN -> plan -> advance -> pointer, and its route annotations."""
