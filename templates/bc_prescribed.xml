<!-- One dof of a node set prescribed as value x lc(t) (absolute, not relative to the step start). -->
<bc name="shift" node_set="hyoid" type="prescribed displacement">
	<dof>x</dof>
	<value lc="1">1</value>
	<relative>0</relative>
</bc>
