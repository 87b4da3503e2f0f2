<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="zh_CN">
<context>
    <name>ArmTransformTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="89" />
        <source>Click three or more reference marks the arm's probe was jogged to, Apply, then type the arm's coordinates of each mark (metres).</source>
        <translation>在点云中点击三个或更多标定标记（机械臂探头点动到过的位置），点“应用”，再输入每个标记的机械臂坐标（米）。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="96" />
        <source>residual (mm)</source>
        <translation>残差 (mm)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="105" />
        <source>Fit transform</source>
        <translation>拟合变换</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="106" />
        <source>Use this transform</source>
        <translation>采用此变换</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="133" />
        <source>Enter the arm coordinates of each mark, then Fit.</source>
        <translation>输入每个标记的机械臂坐标，然后点“拟合”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="147" />
        <source>Mark %d has no valid arm coordinates.</source>
        <translation>标记 %d 没有有效的机械臂坐标。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/arm_transform.py" line="167" />
        <source>RMS %.1f mm; largest residual %.1f mm at mark %d.</source>
        <translation>均方根 %.1f mm；最大残差 %.1f mm，位于标记 %d。</translation>
    </message>
</context>
<context>
    <name>CloudView</name>
    <message>
        <location filename="../../truckloc_gui/view3d.py" line="340" />
        <source>5 m</source>
        <translation>5 米</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/view3d.py" line="549" />
        <source>intensity</source>
        <translation>反射强度</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/view3d.py" line="552" />
        <source>height (m)</source>
        <translation>高度 (m)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/view3d.py" line="554" />
        <source>z (m)</source>
        <translation>z (m)</translation>
    </message>
</context>
<context>
    <name>Errors</name>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="31" />
        <source>The device</source>
        <translation>该设备</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="33" />
        <source>Device disconnected</source>
        <translation>设备已断开</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="35" />
        <source>%s: %s

Check its cable and power, then press Connect and try again.</source>
        <translation>%s：%s

请检查电缆和电源，然后点“连接”并重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="39" />
        <source>Device not answering</source>
        <translation>设备无应答</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="41" />
        <source>%s: %s

Check that it is switched on and that the port settings in the station file are right, then try again.</source>
        <translation>%s：%s

请确认设备已开机、站点文件中的端口设置正确，然后重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="47" />
        <source>Device answered wrongly</source>
        <translation>设备应答错误</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="49" />
        <source>%s: %s

Check the port, baud rate and unit id in the station file; if it persists, call the maintenance technician.</source>
        <translation>%s：%s

请检查站点文件中的端口、波特率和从站地址；如仍出现，请联系维护技术员。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="55" />
        <source>Device fault</source>
        <translation>设备故障</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="55" />
        <source>%s: %s

Clear the fault on the device, then press Connect and try again.</source>
        <translation>%s：%s

请在设备上清除故障，然后点“连接”并重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="59" />
        <source>Cannot use this input</source>
        <translation>无法使用此输入</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="61" />
        <source>%s

Correct the file or value and try again.</source>
        <translation>%s

请修正文件或数值后重试。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="65" />
        <source>Cannot continue</source>
        <translation>无法继续</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="67" />
        <source>Out of memory</source>
        <translation>内存不足</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="67" />
        <source>Not enough memory; open a scan with fewer points.</source>
        <translation>内存不足；请打开点数更少的扫描。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="72" />
        <source>File or device error</source>
        <translation>文件或设备错误</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="75" />
        <source>Unexpected error</source>
        <translation>意外错误</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/errors_ui.py" line="75" />
        <source>Something went wrong inside truckloc (%s: %s). The details are in the log file %s. Press Next truck to start over; if it happens again, call the maintenance technician.</source>
        <translation>truckloc 内部出错（%s：%s）。详细信息见日志文件 %s。请点“下一辆车”重新开始；如再次出现，请联系维护技术员。</translation>
    </message>
</context>
<context>
    <name>FilesTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="112" />
        <source>Load site file...</source>
        <translation>加载场地文件…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="113" />
        <source>Save site file</source>
        <translation>保存场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="114" />
        <source>Save site file as...</source>
        <translation>场地文件另存为…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="115" />
        <source>Load station file...</source>
        <translation>加载站点文件…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="116" />
        <source>Save station file</source>
        <translation>保存站点文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="117" />
        <source>Change technician PIN...</source>
        <translation>修改技术员密码…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="118" />
        <source>Site file:</source>
        <translation>场地文件：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="122" />
        <source>Station file:</source>
        <translation>站点文件：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="126" />
        <source>Every save keeps the previous file as &lt;name&gt;.bak.</source>
        <translation>每次保存都会把上一版保留为 &lt;文件名&gt;.bak。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="135" />
        <location filename="../../truckloc_gui/widgets/technician.py" line="142" />
        <source>New PIN</source>
        <translation>新密码</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="136" />
        <source>New technician PIN (4 or more digits):</source>
        <translation>新的技术员密码（4 位或更多数字）：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="142" />
        <source>Repeat the new PIN:</source>
        <translation>再次输入新密码：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="148" />
        <source>PIN not changed: the two entries differ or are not 4+ digits.</source>
        <translation>密码未修改：两次输入不一致或不足 4 位数字。</translation>
    </message>
</context>
<context>
    <name>GroundTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="39" />
        <source>Click three or more points on bare ground around the parking area, then Apply to fit the ground plane.</source>
        <translation>在停车区周围的裸露地面上点击三个或更多点，然后点“应用”拟合地平面。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="44" />
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="124" />
        <source>No fit yet.</source>
        <translation>尚未拟合。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="48" />
        <source>Accept fit</source>
        <translation>接受拟合</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="49" />
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="70" />
        <source>Open or scan a cloud and load a site first.</source>
        <translation>请先打开或扫描点云，并加载场地文件。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="77" />
        <source>Fitting the ground plane...</source>
        <translation>正在拟合地平面…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="88" />
        <source>Tilt %.2f°, fit RMS %.1f mm over %d points.</source>
        <translation>倾角 %.2f°，拟合均方根 %.1f mm，共 %d 个点。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/ground_tab.py" line="95" />
        <source>The fit failed: %s</source>
        <translation>拟合失败：%s</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="53" />
        <source>truckloc — grain truck sampling station</source>
        <translation>truckloc — 粮食车辆扦样站</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="73" />
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="78" />
        <source>Technician</source>
        <translation>技术员</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="111" />
        <source>Open scan...</source>
        <translation>打开扫描…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="112" />
        <source>Save scan...</source>
        <translation>保存扫描…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="113" />
        <source>Top view</source>
        <translation>俯视图</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="114" />
        <source>Perspective</source>
        <translation>透视图</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="115" />
        <source>Fit view</source>
        <translation>适应视图</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="116" />
        <source>Technician mode</source>
        <translation>技术员模式</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="120" />
        <source>Colour by height</source>
        <translation>按高度着色</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="123" />
        <source>Colour by intensity</source>
        <translation>按强度着色</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="130" />
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="147" />
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="151" />
        <location filename="../../truckloc_gui/main_window.py" line="667" />
        <source>Quit</source>
        <translation>退出</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="152" />
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="161" />
        <source>&amp;Technician</source>
        <translation>技术员(&amp;T)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="163" />
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="181" />
        <location filename="../../truckloc_gui/main_window.py" line="209" />
        <location filename="../../truckloc_gui/main_window.py" line="307" />
        <location filename="../../truckloc_gui/main_window.py" line="371" />
        <source>Scanner</source>
        <translation>扫描仪</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="182" />
        <location filename="../../truckloc_gui/main_window.py" line="312" />
        <source>Arm</source>
        <translation>机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="183" />
        <source>no site file</source>
        <translation>无场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="256" />
        <source>site: %s</source>
        <translation>场地：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="255" />
        <location filename="../../truckloc_gui/session.py" line="38" />
        <source>(unsaved)</source>
        <translation>（未保存）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="233" />
        <source>Open or scan a cloud and load a site first.</source>
        <translation>请先打开或扫描点云，并加载场地文件。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="251" />
        <source>simulated</source>
        <translation>模拟</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="269" />
        <source>site: %s (changed, not saved)</source>
        <translation>场地：%s（已修改，未保存）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="277" />
        <source>Finish or abort the current step first.</source>
        <translation>请先完成或中止当前步骤。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="287" />
        <source>Ports applied; save the station file to keep them.</source>
        <translation>端口已应用；保存站点文件以保留设置。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="297" />
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="298" />
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="299" />
        <source>busy</source>
        <translation>工作中</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="300" />
        <source>fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="330" />
        <source>No scanner is configured; load a station file.</source>
        <translation>未配置扫描仪；请加载站点文件。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="341" />
        <source>Scanning... keep the area clear.</source>
        <translation>正在扫描…请保持区域无人。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="361" />
        <source>Scan complete: %s points. Press Locate.</source>
        <translation>扫描完成：%s 个点。请点“定位”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="370" />
        <source>The scan did not complete.</source>
        <translation>扫描未完成。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="376" />
        <source>Scan aborted.</source>
        <translation>扫描已中止。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="387" />
        <source>No site file is loaded; a technician must load one.</source>
        <translation>未加载场地文件；需由技术员加载。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="394" />
        <source>Locating the compartment...</source>
        <translation>正在定位车厢…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="398" />
        <source>Locating: %s</source>
        <translation>定位中：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="408" />
        <source>Review the result, then press Send to arm.</source>
        <translation>请核对结果，然后点“发送到机械臂”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="411" />
        <source>Refused: %s Ask the driver to re-park, then scan again.</source>
        <translation>拒绝：%s 请司机重新停车，然后再次扫描。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="417" />
        <source>Locate failed.</source>
        <translation>定位失败。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="424" />
        <source>The arm is sampling. Keep clear of the arm.</source>
        <translation>机械臂正在扦样，请远离机械臂。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="439" />
        <source>All %d points sampled. Press Next truck.</source>
        <translation>全部 %d 个点已扦样。请点“下一辆车”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="444" />
        <source>Sampling aborted after %d of %d points.</source>
        <translation>扦样已中止：完成 %d / %d 个点。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="451" />
        <source>The arm reported fault %d after %d of %d points; clear it on the arm's panel.</source>
        <translation>机械臂报告故障 %d（完成 %d / %d 个点）；请在机械臂面板上清除。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="458" />
        <source>Sampling stopped: the arm link failed.</source>
        <translation>扦样停止：机械臂通信失败。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="212" />
        <location filename="../../truckloc_gui/main_window.py" line="459" />
        <source>Sampling arm</source>
        <translation>扦样机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="466" />
        <source>Stopping the scan...</source>
        <translation>正在停止扫描…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="469" />
        <source>Locate aborted.</source>
        <translation>定位已中止。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="472" />
        <source>Aborting the plan...</source>
        <translation>正在中止扦样计划…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="484" />
        <source>Waiting for a truck.</source>
        <translation>等待车辆。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="490" />
        <source>Open a recorded scan</source>
        <translation>打开已记录的扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="499" />
        <source>Opening %s...</source>
        <translation>正在打开 %s…</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="514" />
        <source>Opened %s (%s points). Press Locate.</source>
        <translation>已打开 %s（%s 个点）。请点“定位”。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="527" />
        <source>Save the scan</source>
        <translation>保存扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="538" />
        <source>Scan saved to %s</source>
        <translation>扫描已保存到 %s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="546" />
        <source>Load a site file</source>
        <translation>加载场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="562" />
        <source>Save the site file</source>
        <translation>保存场地文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="583" />
        <source>Site saved to %s (previous kept as .bak)</source>
        <translation>场地文件已保存到 %s（上一版保留为 .bak）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="589" />
        <source>Load a station file</source>
        <translation>加载站点文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="607" />
        <source>Save the station file</source>
        <translation>保存站点文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="621" />
        <source>Station saved to %s (previous kept as .bak)</source>
        <translation>站点文件已保存到 %s（上一版保留为 .bak）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="641" />
        <source>Wrong PIN.</source>
        <translation>密码错误。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="648" />
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="649" />
        <source>The new language is used the next time truckloc starts.</source>
        <translation>新语言将在下次启动 truckloc 时生效。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/main_window.py" line="667" />
        <source>The arm is sampling. Abort the plan and quit?</source>
        <translation>机械臂正在扦样。中止计划并退出吗？</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/session.py" line="50" />
        <source>(from the simulator)</source>
        <translation>（来自模拟器）</translation>
    </message>
</context>
<context>
    <name>OperatorPanel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="52" />
        <source>1 Scan</source>
        <translation>1 扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="53" />
        <source>2 Locate</source>
        <translation>2 定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="54" />
        <source>3 Review</source>
        <translation>3 核对</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="55" />
        <source>4 Sample</source>
        <translation>4 扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="56" />
        <source>5 Done</source>
        <translation>5 完成</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="66" />
        <source>Scanner</source>
        <translation>扫描仪</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="69" />
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="70" />
        <source>State:</source>
        <translation>状态：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="75" />
        <source>Progress:</source>
        <translation>进度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="78" />
        <source>Motor angle:</source>
        <translation>电机角度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="79" />
        <source>Points:</source>
        <translation>点数：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="82" />
        <source>Next action</source>
        <translation>下一步操作</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="84" />
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="85" />
        <source>Locate</source>
        <translation>定位</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="86" />
        <source>Send to arm</source>
        <translation>发送到机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="87" />
        <source>Next truck</source>
        <translation>下一辆车</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="88" />
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="97" />
        <source>Waiting for a truck.</source>
        <translation>等待车辆。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="102" />
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="114" />
        <source>Length:</source>
        <translation>长度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="115" />
        <source>Width:</source>
        <translation>宽度：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="116" />
        <source>Quality:</source>
        <translation>质量：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="118" />
        <source>Corner</source>
        <translation>角点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="122" />
        <source>Sampling</source>
        <translation>扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="127" />
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="207" />
        <source>%v of %m points</source>
        <translation>%v / %m 个点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="129" />
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="177" />
        <source>No result yet</source>
        <translation>暂无结果</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="184" />
        <source>PASS — ready to sample</source>
        <translation>通过 — 可以扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="189" />
        <source>REFUSED: %s</source>
        <translation>拒绝：%s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="211" />
        <source>sampled</source>
        <translation>已扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="213" />
        <source>moving</source>
        <translation>移动中</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="213" />
        <source>sampling</source>
        <translation>扦样中</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="215" />
        <source>waiting</source>
        <translation>等待</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="245" />
        <source>ROI points %s</source>
        <translation>ROI 点数 %s</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="249" />
        <source>side</source>
        <translation>侧板</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="250" />
        <source>rear</source>
        <translation>后板</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="256" />
        <source>%s line RMS %.0f mm</source>
        <translation>%s 直线均方根 %.0f mm</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="262" />
        <source>corner angle %.1f°</source>
        <translation>角点夹角 %.1f°</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/operator_panel.py" line="268" />
        <source>ground tilt %.2f°</source>
        <translation>地面倾角 %.2f°</translation>
    </message>
<message><location filename="../../truckloc_gui/widgets/operator_panel.py" /><source>Truck id:</source><translation>车牌号/票号：</translation></message><message><location filename="../../truckloc_gui/widgets/operator_panel.py" /><source>registration or ticket number</source><translation>车牌号或过磅票号</translation></message><message><location filename="../../truckloc_gui/widgets/operator_panel.py" /><source>The truck id is %d characters long; at most %d are allowed.</source><translation>车牌号/票号长 %d 个字符；最多允许 %d 个。</translation></message><message><location filename="../../truckloc_gui/widgets/operator_panel.py" /><source>The truck id may not hold %s: only letters, digits, spaces and - _ . / · (correct it or clear it).</source><translation>车牌号/票号不能包含 %s：只能包含字母、数字、空格和 - _ . / · （请改正或清空）。</translation></message></context>
<context>
    <name>PickPanel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="58" />
        <source>Start picking</source>
        <translation>开始选点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="65" />
        <source>Undo last</source>
        <translation>撤销上一点</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="66" />
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="67" />
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message numerus="yes">
        <location filename="../../truckloc_gui/widgets/pick_panel.py" line="150" />
        <source>click %n more point(s) in the view</source>
        <translation><numerusform>请在视图中再点击 %n 个点</numerusform></translation>
    </message>
</context>
<context>
    <name>SettingsTab</name>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="43" />
        <source>Layout</source>
        <translation>布局</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="46" />
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="50" />
        <source>automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="47" />
        <source>left</source>
        <translation>左侧</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="48" />
        <source>right</source>
        <translation>右侧</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="51" />
        <source>near</source>
        <translation>近端</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="52" />
        <source>far</source>
        <translation>远端</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="53" />
        <source>Side facing the scanner:</source>
        <translation>朝向扫描仪的一侧：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="54" />
        <source>Rear panel:</source>
        <translation>后板位置：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="56" />
        <source>ROI minimum height (m):</source>
        <translation>ROI 最低高度 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="59" />
        <source>Sampling</source>
        <translation>扦样</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="65" />
        <source>random each truck</source>
        <translation>每辆车随机</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="66" />
        <source>Margin from the walls (m):</source>
        <translation>距厢壁边距 (m)：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="67" />
        <source>Number of points:</source>
        <translation>扦样点数：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="68" />
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="71" />
        <source>Method parameters</source>
        <translation>算法参数</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="75" />
        <source>Serial ports (station file)</source>
        <translation>串口（站点文件）</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="79" />
        <source>Refresh the list of ports</source>
        <translation>刷新端口列表</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="80" />
        <source>Sampling arm:</source>
        <translation>扦样机械臂：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="81" />
        <source>Scanner motor:</source>
        <translation>扫描仪电机：</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="83" />
        <source>Apply ports and reconnect</source>
        <translation>应用端口并重新连接</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="88" />
        <source>Apply settings</source>
        <translation>应用设置</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/settings_tab.py" line="175" />
        <source>The seed must be a whole number or empty.</source>
        <translation>随机种子必须是整数或留空。</translation>
    </message>
</context>
<context>
    <name>TechnicianPanel</name>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="43" />
        <source>Click the four corners of the parking rectangle in order around it. Drag a numbered corner to move it; Cancel keeps the old ROI.</source>
        <translation>按顺序点击停车矩形的四个角点。拖动带编号的角点可移动它；“取消”保留原 ROI。</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="54" />
        <source>Ground</source>
        <translation>地面</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="55" />
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="56" />
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="57" />
        <source>Arm</source>
        <translation>机械臂</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="58" />
        <source>Files</source>
        <translation>文件</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="158" />
        <source>Technician mode</source>
        <translation>技术员模式</translation>
    </message>
    <message>
        <location filename="../../truckloc_gui/widgets/technician.py" line="159" />
        <source>Technician PIN:</source>
        <translation>技术员密码：</translation>
    </message>
</context>
</TS>