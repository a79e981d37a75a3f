<!-- A muscle control's material with a scheme's muscle_law = "muscle" (or assign's muscle-law option): FEBio's
     muscle material (Blemker's active muscle, FEBioMech/FEMuscleMaterial.cpp). Its passive matrix is chosen to
     match the Mooney-Rivlin matrix of Table 4.2 (c1 = 0.03, c2 = 0.01 MPa: small-strain shear modulus
     mu = 2(c1 + c2) = 0.08 MPa) at small strain: along- and cross-fibre shear G1 = G2 = mu/2, extension along the
     fibre (9/4) G3 = (3/2) mu, so G3 = 2 mu/3; no passive fibre (p1 = 0), as the Table 4.2 material has none;
     optimal fibre length at the reference (Lofl = 1); k as the mucosa's. The writer sets id, name, the
     activation's load curve and smax (full activation, tonguepipe.model.FULL_ACTIVATION_MPA: the active fibre
     stress at the optimal length is smax times the activation). -->
<material id="1" name="MUSCLE" type="muscle material">
	<g1>0.04</g1>
	<g2>0.04</g2>
	<g3>0.0533333333333</g3>
	<p1>0</p1>
	<p2>0</p2>
	<Lofl>1</Lofl>
	<lam_max>1</lam_max>
	<smax/>
	<activation lc="1">1</activation>
	<k>30</k>
	<fiber type="user"/>
</material>
