<!-- All three dofs of a node set held at zero. -->
<bc name="fix" node_set="fixed" type="zero displacement">
	<x_dof>1</x_dof>
	<y_dof>1</y_dof>
	<z_dof>1</z_dof>
</bc>
