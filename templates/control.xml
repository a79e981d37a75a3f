<!-- Control of a tonguepipe run deck (FEBio spec 4.0), after reference/febio/dev/c02_sl. The deck writer
     sets time_steps, step_size, output_stride and plot_level, and removes time_stepper for fixed stepping
     (no auto stepper: stepping="fixed", 20 x 0.005 s per phase, docs/design/deck-conventions.md §3). -->
<Control>
	<analysis>STATIC</analysis>
	<time_steps>10</time_steps>
	<step_size>0.01</step_size>
	<plot_level>PLOT_MAJOR_ITRS</plot_level>
	<output_level>OUTPUT_MAJOR_ITRS</output_level>
	<output_stride>1</output_stride>
	<time_stepper type="default">
		<max_retries>5</max_retries>
		<opt_iter>10</opt_iter>
		<dtmin>0.001</dtmin>
		<dtmax>0.01</dtmax>
	</time_stepper>
	<solver type="solid">
		<symmetric_stiffness>symmetric</symmetric_stiffness>
		<optimize_bw>1</optimize_bw>
		<dtol>0.001</dtol>
		<etol>0.01</etol>
		<rtol>0</rtol>
		<lstol>0.9</lstol>
		<max_refs>15</max_refs>
		<qn_method type="BFGS">
			<max_ups>10</max_ups>
		</qn_method>
	</solver>
</Control>
