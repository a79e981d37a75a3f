<!-- The passive mucosa (Table 4.2): uncoupled Mooney-Rivlin, U = k/2 (ln J)^2 (FEBio's default). -->
<material id="1" name="mucosa" type="Mooney-Rivlin">
	<c1>0.03</c1>
	<c2>0.01</c2>
	<k>30</k>
</material>
