<!-- A muscle control's material (Table 4.2): uncoupled trans-iso Mooney-Rivlin with no passive fibre
     (c3 = 1e-12, c4 = c5 = 0, lam_max = 1: c3 = 0 is NaN in FEBio >= 4.6, docs/design/deck-conventions.md §5) and FEBio's default
     (coupled) active contraction. The writer sets id, name, ascl with its load curve and Tmax (full activation): the
     encoding of tonguepipe/activation.py. -->
<material id="1" name="MUSCLE" type="trans iso Mooney-Rivlin">
	<c1>0.03</c1>
	<c2>0.01</c2>
	<c3>1e-12</c3>
	<c4>0</c4>
	<c5>0</c5>
	<lam_max>1</lam_max>
	<k>30</k>
	<fiber type="user"/>
	<active_contraction>
		<ascl lc="1">1</ascl>
		<Tmax/>
		<ca0>4.35</ca0>
		<camax>4.35</camax>
		<beta>4.75</beta>
		<l0>1.58</l0>
		<refl>2.04</refl>
	</active_contraction>
</material>
