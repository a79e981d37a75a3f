<!-- The tongue-palate contact (issue 31): FEBio's sliding-elastic interface between the tongue's dorsum
     (primary) and the palate's fixed layer (secondary), frictionless, no tension, by the penalty method
     with FEBio's automatic penalty (scaled by the tongue's stiffness at each facet) and a symmetrised
     stiffness (the run decks' solver is symmetric). One pass: the palate is fixed and much coarser
     than nothing it could press into. The writer sets nothing here; surface_pair is the SurfacePair
     of model.feb (tonguepipe.deck.shared.CONTACT_PAIR). -->
<contact name="tongue_palate" surface_pair="tongue_palate" type="sliding-elastic">
	<laugon>PENALTY</laugon>
	<tolerance>0.2</tolerance>
	<gaptol>0</gaptol>
	<penalty>1</penalty>
	<auto_penalty>1</auto_penalty>
	<update_penalty>0</update_penalty>
	<two_pass>0</two_pass>
	<knmult>1</knmult>
	<search_tol>0.01</search_tol>
	<symmetric_stiffness>1</symmetric_stiffness>
	<search_radius>1</search_radius>
	<seg_up>0</seg_up>
	<tension>0</tension>
	<minaug>0</minaug>
	<maxaug>10</maxaug>
	<fric_coeff>0</fric_coeff>
	<smooth_aug>0</smooth_aug>
	<flip_primary>0</flip_primary>
	<flip_secondary>0</flip_secondary>
	<offset>0</offset>
</contact>
