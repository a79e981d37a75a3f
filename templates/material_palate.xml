<!-- The palate's layer (issue 31): every node of it is fixed (Boundary fix_palate), so its material
     carries no load; a stiff neo-Hookean (bone-like, 1 GPa) so that it is a solid like any other. -->
<material id="1" name="palate" type="neo-Hookean">
	<density>1</density>
	<E>1000</E>
	<v>0.3</v>
</material>
