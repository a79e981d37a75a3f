<!-- One load curve; the writer sets id, name and the points. -->
<load_controller id="1" name="LC" type="loadcurve">
	<interpolate>LINEAR</interpolate>
	<extend>CONSTANT</extend>
	<points>
		<pt>0,0</pt>
	</points>
</load_controller>
