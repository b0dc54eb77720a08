<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>nf::op::CalibrationRun</name>
    <message>
        <source>the calibration window was closed</source>
        <translation>标定窗口已关闭</translation>
    </message>
    <message>
        <source>a calibration is already running</source>
        <translation>已有标定正在进行</translation>
    </message>
    <message>
        <source>a session is running on the instrument</source>
        <translation>仪器上正在进行寻北测量</translation>
    </message>
    <message>
        <source>the instrument is not connected</source>
        <translation>仪器未连接</translation>
    </message>
    <message>
        <source>the calibration run is not archived: %1</source>
        <translation>标定运行未存档：%1</translation>
    </message>
</context>
<context>
    <name>nf::op::Characterisation</name>
    <message>
        <source>not a recording (expected a binary .nfr or a .csv file)</source>
        <translation>不是记录文件（应为二进制 .nfr 或 .csv 文件）</translation>
    </message>
    <message>
        <source>a CSV recording carries no instrument; expected a binary .nfr recording</source>
        <translation>CSV 记录不含仪器参数；应为二进制 .nfr 记录</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>no recordings given</source>
        <translation>未给出记录</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has another sample rate than the first recording</source>
        <translation>“%1”的采样率与第一个记录不同</translation>
    </message>
    <message>
        <source>&apos;%1&apos;: cannot be read again for its checksum</source>
        <translation>“%1”：无法再次读取以计算校验和</translation>
    </message>
    <message>
        <source>the recordings are too short for an Allan deviation (%1 s; at least about %2 s are needed)</source>
        <translation>记录太短，无法计算阿伦标准差（%1 s；至少约需 %2 s）</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>无法读取%1：%2</translation>
    </message>
    <message>
        <source>%1 has no raw samples to characterise</source>
        <translation>%1 没有可用于特性测定的原始采样</translation>
    </message>
    <message>
        <source>archived session #%1</source>
        <translation>存档会话 #%1</translation>
    </message>
    <message>
        <source>#%1  %2  %3  (%4 samples)</source>
        <translation>#%1  %2  %3（%4 个采样）</translation>
    </message>
</context>
<context>
    <name>nf::op::CharacterisationRunner</name>
    <message>
        <source>a characterisation is already running</source>
        <translation>已有一个表征正在运行</translation>
    </message>
    <message>
        <source>no recordings given</source>
        <translation>未给出记录</translation>
    </message>
    <message>
        <source>no archive is set</source>
        <translation>未设置存档</translation>
    </message>
</context>
<context>
    <name>nf::op::ConnectionProbe</name>
    <message>
        <source>acquisition board: no answer within 3 s</source>
        <translation>采集板：3 秒内无应答</translation>
    </message>
</context>
<context>
    <name>nf::op::DateRange</name>
    <message>
        <source>the first day (%1) is after the last day (%2)</source>
        <translation>起始日（%1）晚于结束日（%2）</translation>
    </message>
</context>
<context>
    <name>nf::op::JobView</name>
    <message>
        <source>%1 ± %2</source>
        <translation>%1 ± %2</translation>
    </message>
    <message>
        <source>%1 (n = %2)</source>
        <translation>%1（n = %2）</translation>
    </message>
    <message>
        <source>  E %1 m N %2 m (%3)</source>
        <translation>  E %1 m N %2 m（%3）</translation>
    </message>
    <message>
        <source>  γ = %1</source>
        <translation>  γ = %1</translation>
    </message>
    <message>
        <source>  γ not given</source>
        <translation>  未给出 γ</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>已剔除：%1</translation>
    </message>
    <message>
        <source>invalid QA: %1</source>
        <translation>质量检查未通过：%1</translation>
    </message>
    <message>
        <source>used</source>
        <translation>已采用</translation>
    </message>
    <message>
        <source>not counted</source>
        <translation>未计入</translation>
    </message>
    <message>
        <source>before</source>
        <translation>前</translation>
    </message>
    <message>
        <source>middle</source>
        <translation>中</translation>
    </message>
    <message>
        <source>after</source>
        <translation>后</translation>
    </message>
    <message>
        <source>Run-to-run spread</source>
        <translation>测回间互差</translation>
    </message>
    <message>
        <source>Mean error of the orientation</source>
        <translation>定向中误差</translation>
    </message>
    <message>
        <source>Constant drift before/after</source>
        <translation>前后仪器常数变化</translation>
    </message>
    <message>
        <source>Independent orientations</source>
        <translation>独立定向互差</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>add a known edge</source>
        <translation>请添加已知边</translation>
    </message>
    <message>
        <source>add an edge to orient</source>
        <translation>请添加待定边</translation>
    </message>
    <message>
        <source>known edge %1 (%2): run %3 of %4</source>
        <translation>已知边 %1（%2）：第 %3 测回，共 %4 测回</translation>
    </message>
    <message>
        <source>edge to orient %1: run %2 of %3</source>
        <translation>待定边 %1：第 %2 测回，共 %3 测回</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>custom limits</source>
        <translation>自定义限差</translation>
    </message>
    <message>
        <source>%1 class</source>
        <translation>%1 级</translation>
    </message>
    <message>
        <source>procedure %1 · tolerances %2 · unit %3</source>
        <translation>程序 %1 · 限差 %2 · 单位 %3</translation>
    </message>
    <message>
        <source>DMS</source>
        <translation>度分秒</translation>
    </message>
    <message>
        <source>known edge α₀ = %1 ± %2</source>
        <translation>已知边 α₀ = %1 ± %2</translation>
    </message>
    <message>
        <source>to orient</source>
        <translation>待定</translation>
    </message>
    <message>
        <source>± %1</source>
        <translation>± %1</translation>
    </message>
    <message>
        <source>back azimuth %1</source>
        <translation>反方位角 %1</translation>
    </message>
    <message>
        <source>Δ after − Δ before</source>
        <translation>测后 Δ − 测前 Δ</translation>
    </message>
</context>
<context>
    <name>nf::op::Language</name>
    <message>
        <source>System language</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <source>cannot set the language &apos;%1&apos; before the application object exists</source>
        <translation>应用程序对象创建之前无法设置语言“%1”</translation>
    </message>
    <message>
        <source>unknown language &apos;%1&apos; (expected one of: %2)</source>
        <translation>未知语言“%1”（应为以下之一：%2）</translation>
    </message>
    <message>
        <source>no catalogue for &apos;%1&apos; in %2 (expected %3_%1.qm)</source>
        <translation>%2 中没有“%1”的翻译文件（应为 %3_%1.qm）</translation>
    </message>
</context>
<context>
    <name>nf::op::Quality</name>
    <message>
        <source>Earth rate</source>
        <translation>地球自转角速度</translation>
    </message>
    <message>
        <source>The measured horizontal Earth rate is %1 % of the expected value: the model fits.</source>
        <translation>实测地球自转角速度水平分量为期望值的 %1 %：模型吻合。</translation>
    </message>
    <message>
        <source>The measured horizontal Earth rate is %1 % of the expected value. Check the site latitude and the instrument profile (tilt, scale factor); make sure the base did not move (vehicle, wind, people) during the session, then repeat it.</source>
        <translation>实测地球自转角速度水平分量为期望值的 %1 %。请检查站点纬度和仪器参数（倾角、标度因数），确认测量期间基座未发生移动（车辆、风、人员），然后重新测量。</translation>
    </message>
    <message>
        <source>No result yet.</source>
        <translation>尚无结果。</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Residual RMS %1 per sample, as expected from the pulse quantisation and the gyro noise.</source>
        <translation>每个采样的残差均方根为 %1，与脉冲量化和陀螺噪声的预期相符。</translation>
    </message>
    <message>
        <source>Residual RMS %1 per sample is %2 times what quantisation and gyro noise explain: vibration, a table-rate ripple or a disturbed base. Look at the residual plot, remove the disturbance and repeat the session.</source>
        <translation>每个采样的残差均方根 %1 是量化和陀螺噪声所能解释值的 %2 倍：可能存在振动、转台转速波动或基座受扰。请查看残差曲线，消除干扰后重新测量。</translation>
    </message>
    <message>
        <source>Dropped samples</source>
        <translation>丢失采样</translation>
    </message>
    <message>
        <source>No sample was lost on the link.</source>
        <translation>链路上没有丢失采样。</translation>
    </message>
    <message>
        <source>%1 samples were lost in %2 gaps. The result accounts for them, but a link that drops data is unreliable: use a shorter cable or a better USB adapter, set the adapter&apos;s latency timer to 1 ms, and close other programs using the port.</source>
        <translation>在 %2 处间断中丢失了 %1 个采样。结果已考虑这些丢失，但丢数据的链路不可靠：请使用更短的电缆或更好的 USB 转换器，将转换器的延迟计时器设为 1 ms，并关闭占用该端口的其他程序。</translation>
    </message>
    <message>
        <source>No samples yet.</source>
        <translation>尚无采样。</translation>
    </message>
    <message>
        <source>Table rate</source>
        <translation>转台转速</translation>
    </message>
    <message>
        <source>The table turned at a steady rate.</source>
        <translation>转台转速平稳。</translation>
    </message>
    <message>
        <source>The table rate varied by %1 % rms. Check the turntable drive and its load, and that nothing rubs against the rotating part.</source>
        <translation>转台转速波动为 %1 %（均方根）。请检查转台驱动及其负载，并确认没有物体与转动部分摩擦。</translation>
    </message>
    <message>
        <source>Level tilt</source>
        <translation>水平倾角</translation>
    </message>
    <message>
        <source>The base is level (tilt %1).</source>
        <translation>基座水平（倾角 %1）。</translation>
    </message>
    <message>
        <source>The rotation axis is tilted by %1, which can move the azimuth by about %2 at this latitude. Level the base with its footscrews and repeat the session.</source>
        <translation>旋转轴倾斜 %1，在此纬度可使方位角偏移约 %2。请用脚螺旋调平基座后重新测量。</translation>
    </message>
    <message>
        <source>Sigma</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Sigma is %1 times the planned %2, as the instrument profile predicts.</source>
        <translation>σ 是计划值 %2 的 %1 倍，与仪器参数的预测一致。</translation>
    </message>
    <message>
        <source>Sigma is %1 times the planned %2 (red above %3 times): the gyro is noisier than its profile says, or the session was disturbed. Check the instrument profile&apos;s ARW and the base, then repeat the session.</source>
        <translation>σ 是计划值 %2 的 %1 倍（超过 %3 倍为红色）：陀螺噪声大于其参数所述，或测量受到干扰。请检查仪器参数中的 ARW 和基座，然后重新测量。</translation>
    </message>
    <message>
        <source>The instrument profile gives no ARW, so there is no planned sigma to compare with.</source>
        <translation>仪器参数未给出 ARW，因此没有可比较的计划 σ。</translation>
    </message>
    <message>
        <source>Implausible data</source>
        <translation>不可能的数据</translation>
    </message>
    <message>
        <source>Every gyro increment was physically possible.</source>
        <translation>所有陀螺增量在物理上都是可能的。</translation>
    </message>
    <message>
        <source>%1 gyro increments were physically impossible (a corrupt value) and were left out as gaps. Check the cable and the board; if it recurs, the board&apos;s counter or link is faulty.</source>
        <translation>%1 个陀螺增量在物理上不可能（数值损坏），已作为间隙剔除。请检查电缆和采集板；若反复出现，说明采集板的计数器或链路有故障。</translation>
    </message>
    <message>
        <source>Turntable error</source>
        <translation>转台误差</translation>
    </message>
    <message>
        <source>compensated</source>
        <translation>已补偿</translation>
    </message>
    <message>
        <source>The turntable&apos;s angle error was compensated with the loaded calibration.</source>
        <translation>转台的角度误差已用加载的标定补偿。</translation>
    </message>
    <message>
        <source>reversal</source>
        <translation>正反转</translation>
    </message>
    <message>
        <source>The reversal cancels the first harmonic of the turntable&apos;s angle error.</source>
        <translation>正反转抵消了转台角度误差的一次谐波。</translation>
    </message>
    <message>
        <source>up to %1</source>
        <translation>最大 %1</translation>
    </message>
    <message>
        <source>Not compensated and no reversal: sigma does not include the turntable&apos;s periodic error, which the loaded calibration predicts biases this azimuth by up to %1. Tick Compensate, or run a reversal.</source>
        <translation>未补偿且未正反转：σ 不包含转台的周期误差，按加载的标定预测，它会使该方位角偏差最大 %1。请勾选“补偿”，或进行正反转测量。</translation>
    </message>
    <message>
        <source>not included</source>
        <translation>未计入</translation>
    </message>
    <message>
        <source>Not compensated and no reversal: sigma does not include the turntable&apos;s periodic error, and without a calibration its bias is unknown. Load the turntable&apos;s calibration and compensate, or run a reversal.</source>
        <translation>未补偿且未正反转：σ 不包含转台的周期误差，且没有标定时其偏差未知。请加载转台标定并补偿，或进行正反转测量。</translation>
    </message>
    <message>
        <source>Encoder harmonics</source>
        <translation>编码器谐波</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>No turntable angle-error harmonic stands out of the residual noise.</source>
        <translation>残差噪声中没有突出的转台角度误差谐波。</translation>
    </message>
    <message>
        <source>k = %1: %2</source>
        <translation>k = %1：%2</translation>
    </message>
    <message>
        <source>The residuals carry the turntable&apos;s angle error at %1 times the table rate (%2, far above the noise): the turntable is not calibrated, or the loaded calibration is not its own. Sigma does not include this error. Calibrate the turntable (Tools ▸ Calibrate) and compensate, or run a reversal.</source>
        <translation>残差中含有转台角度误差，频率为转速的 %1 倍（%2，远高于噪声）：转台未标定，或加载的标定不是它自己的。σ 不包含此误差。请标定转台（工具 ▸ 标定）并补偿，或进行正反转测量。</translation>
    </message>
    <message>
        <source>Too little data at a steady rate to test for turntable harmonics.</source>
        <translation>稳定转速下的数据太少，无法检验转台谐波。</translation>
    </message>
    <message>
        <source>Encoder noise</source>
        <translation>编码器噪声</translation>
    </message>
    <message>
        <source>The table angle reads with %1 of noise per sample; the result allows for it.</source>
        <translation>转台角度每次读数含 %1 的噪声；结果已计入其影响。</translation>
    </message>
    <message>
        <source>The table angle reads with %1 of noise per sample: a coarse or noisy encoder, or electrical noise on its signal. The result and its sigma allow for it, but a longer session or a better encoder reading would shrink it.</source>
        <translation>转台角度每次读数含 %1 的噪声：编码器分辨率低或噪声大，或其信号受电气干扰。结果及其 σ 已计入其影响，但延长测量时间或改善编码器读数可以减小它。</translation>
    </message>
</context>
<context>
    <name>nf::op::SessionTableModel</name>
    <message>
        <source>no archive is open</source>
        <translation>未打开存档</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>进行中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>被中断</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Date / time</source>
        <translation>日期 / 时间</translation>
    </message>
    <message>
        <source>Station / site</source>
        <translation>测站 / 站点</translation>
    </message>
    <message>
        <source>Azimuth</source>
        <translation>方位角</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Compensated</source>
        <translation>已补偿</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>编号</translation>
    </message>
</context>
<context>
    <name>nf::op::Station</name>
    <message>
        <source>a session is running; the archive cannot change now</source>
        <translation>寻北测量正在进行，现在不能更换存档</translation>
    </message>
    <message>
        <source>a session is running</source>
        <translation>寻北测量正在进行</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1；%2</translation>
    </message>
    <message>
        <source>a session is already running</source>
        <translation>已有寻北测量正在进行</translation>
    </message>
    <message>
        <source>the instrument is not connected</source>
        <translation>仪器未连接</translation>
    </message>
    <message>
        <source>the session is not archived: %1</source>
        <translation>测量未存档：%1</translation>
    </message>
    <message>
        <source>cannot connect: %1</source>
        <translation>无法连接：%1</translation>
    </message>
</context>
<context>
    <name>nf::report::OrientationPdf</name>
    <message>
        <source>before</source>
        <translation>之前</translation>
    </message>
    <message>
        <source>middle</source>
        <translation>中间</translation>
    </message>
    <message>
        <source>after</source>
        <translation>之后</translation>
    </message>
    <message>
        <source>Run-to-run spread on one edge</source>
        <translation>同一边各次测定互差</translation>
    </message>
    <message>
        <source>Mean error of an orientation</source>
        <translation>一次定向的中误差</translation>
    </message>
    <message>
        <source>Constant drift before/after</source>
        <translation>仪器常数前后变化</translation>
    </message>
    <message>
        <source>Two independent orientations</source>
        <translation>两次独立定向互差</translation>
    </message>
    <message>
        <source>degrees, minutes, seconds</source>
        <translation>度分秒</translation>
    </message>
    <message>
        <source>decimal degrees</source>
        <translation>十进制度</translation>
    </message>
    <message>
        <source>gon (400 per circle)</source>
        <translation>百分度（一周 400）</translation>
    </message>
    <message>
        <source>mil (NATO, 6400 per circle)</source>
        <translation>密位（北约，一周 6400）</translation>
    </message>
    <message>
        <source>mil (6000 per circle)</source>
        <translation>密位（一周 6000）</translation>
    </message>
    <message>
        <source>15″ class</source>
        <translation>15″ 级</translation>
    </message>
    <message>
        <source>25″ class</source>
        <translation>25″ 级</translation>
    </message>
    <message>
        <source>the project&apos;s own limits</source>
        <translation>项目自定限差</translation>
    </message>
    <message>
        <source>Stations</source>
        <translation>测站</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测站</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高程</translation>
    </message>
    <message>
        <source>Easting</source>
        <translation>东坐标</translation>
    </message>
    <message>
        <source>Northing</source>
        <translation>北坐标</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>坐标系</translation>
    </message>
    <message>
        <source>Convergence γ</source>
        <translation>子午线收敛角 γ</translation>
    </message>
    <message>
        <source>Laplace L</source>
        <translation>拉普拉斯改正 L</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未给出</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>测回</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>测回</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>边</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>组</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>开始时间（UTC）</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>T</source>
        <translation>T</translation>
    </message>
    <message>
        <source>σ_T</source>
        <translation>σ_T</translation>
    </message>
    <message>
        <source>QA</source>
        <translation>质量</translation>
    </message>
    <message>
        <source>β</source>
        <translation>β</translation>
    </message>
    <message>
        <source>Δ_i</source>
        <translation>Δ_i</translation>
    </message>
    <message>
        <source>A_t</source>
        <translation>A_t</translation>
    </message>
    <message>
        <source>α_t</source>
        <translation>α_t</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Decision</source>
        <translation>决定</translation>
    </message>
    <message>
        <source>Flags</source>
        <translation>标记</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>已剔除</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>已采用</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>Known edge and instrument constant</source>
        <translation>已知边与仪器常数</translation>
    </message>
    <message>
        <source>Known edge</source>
        <translation>已知边</translation>
    </message>
    <message>
        <source>Grid azimuth α₀</source>
        <translation>坐标方位角 α₀</translation>
    </message>
    <message>
        <source>Convergence γ₀</source>
        <translation>子午线收敛角 γ₀</translation>
    </message>
    <message>
        <source>Δ before</source>
        <translation>测前 Δ</translation>
    </message>
    <message>
        <source>Δ after</source>
        <translation>测后 Δ</translation>
    </message>
    <message>
        <source>Difference after − before</source>
        <translation>测后 − 测前 之差</translation>
    </message>
    <message>
        <source>Mean Δ applied</source>
        <translation>采用的平均 Δ</translation>
    </message>
    <message>
        <source>Oriented lines</source>
        <translation>定向边</translation>
    </message>
    <message>
        <source>T (mean)</source>
        <translation>T（平均）</translation>
    </message>
    <message>
        <source>β (mean)</source>
        <translation>β（平均）</translation>
    </message>
    <message>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <source>Grid azimuth α_t</source>
        <translation>坐标方位角 α_t</translation>
    </message>
    <message>
        <source>Back azimuth</source>
        <translation>反方位角</translation>
    </message>
    <message>
        <source>not available</source>
        <translation>不可用</translation>
    </message>
    <message>
        <source>Tolerance checks</source>
        <translation>限差检核</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>检核项</translation>
    </message>
    <message>
        <source>Subject</source>
        <translation>对象</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限差</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>超限</translation>
    </message>
    <message>
        <source>Not available:</source>
        <translation>不可用：</translation>
    </message>
    <message>
        <source>Gyro orientation results</source>
        <translation>陀螺定向成果表</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>项目</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>观测程序</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>限差</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Generated</source>
        <translation>生成于</translation>
    </message>
    <message>
        <source>α_t = T + Δ + β − γ (+ L + δ); back azimuth = α_t ± 180°. Δ = (α₀ + γ₀) − T₀ − β₀.</source>
        <translation>α_t = T + Δ + β − γ（+ L + δ）；反方位角 = α_t ± 180°。Δ = (α₀ + γ₀) − T₀ − β₀。</translation>
    </message>
</context>
<context>
    <name>nf::report::Pdf</name>
    <message>
        <source>Running</source>
        <translation>进行中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>被中断</translation>
    </message>
    <message>
        <source>Azimuth</source>
        <translation>方位角</translation>
    </message>
    <message>
        <source>Compensated</source>
        <translation>已补偿</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Uncompensated</source>
        <translation>未补偿</translation>
    </message>
    <message>
        <source>Earth-rate ratio</source>
        <translation>地球自转角速度比</translation>
    </message>
    <message>
        <source>Residual RMS</source>
        <translation>残差均方根</translation>
    </message>
    <message>
        <source>%1″ per sample</source>
        <translation>每个采样 %1″</translation>
    </message>
    <message>
        <source>Samples / turns</source>
        <translation>采样数 / 圈数</translation>
    </message>
    <message>
        <source>Dropped samples</source>
        <translation>丢失采样</translation>
    </message>
    <message>
        <source>Rate stability</source>
        <translation>转速稳定度</translation>
    </message>
    <message>
        <source>Level tilt</source>
        <translation>水平倾角</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>测量</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>日期（UTC）</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测站</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>θ = %1, Q = %2″/pulse, %3 Hz, %4 counts/turn</source>
        <translation>θ = %1，Q = %2″/脉冲，%3 Hz，%4 计数/圈</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>测量方案</translation>
    </message>
    <message>
        <source>%1 s at %2 °/s%3%4%5</source>
        <translation>%1 s，%2 °/s%3%4%5</translation>
    </message>
    <message>
        <source>, reversal</source>
        <translation>，正反转</translation>
    </message>
    <message>
        <source>, whole turns</source>
        <translation>，整圈</translation>
    </message>
    <message>
        <source>, compensated</source>
        <translation>，已补偿</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Azimuth convergence (minus final, ±1σ)</source>
        <translation>方位角收敛（减去最终值，±1σ）</translation>
    </message>
    <message>
        <source>Residual rate</source>
        <translation>残差角速度</translation>
    </message>
    <message>
        <source>North-finding report</source>
        <translation>寻北测量报告</translation>
    </message>
    <message>
        <source>Generated</source>
        <translation>生成于</translation>
    </message>
    <message>
        <source>Repeatability</source>
        <translation>重复性</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>1σ</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>Std</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>Spread</source>
        <translation>极差</translation>
    </message>
    <message>
        <source>Turntable harmonics</source>
        <translation>转台谐波</translation>
    </message>
    <message>
        <source>&lt;b&gt;detected&lt;/b&gt;: k = %1, %2 — an uncalibrated turntable; σ does not include it</source>
        <translation>&lt;b&gt;已检测到&lt;/b&gt;：k = %1，%2 — 转台未标定；σ 不包含此误差</translation>
    </message>
    <message>
        <source>none detected</source>
        <translation>未检测到</translation>
    </message>
    <message>
        <source>%1 (used by the reprocessed result)</source>
        <translation>%1（重新处理的结果所用）</translation>
    </message>
    <message>
        <source>stored with the result</source>
        <translation>随结果保存</translation>
    </message>
    <message>
        <source>requested, but none was recorded</source>
        <translation>已要求补偿，但未记录标定</translation>
    </message>
    <message>
        <source>Quality checks</source>
        <translation>质量检查</translation>
    </message>
    <message>
        <source>✓ pass</source>
        <translation>✓ 合格</translation>
    </message>
    <message>
        <source>⚠ warning</source>
        <translation>⚠ 警告</translation>
    </message>
    <message>
        <source>✗ fail</source>
        <translation>✗ 不合格</translation>
    </message>
    <message>
        <source>not judged</source>
        <translation>未判定</translation>
    </message>
    <message>
        <source>Board frame profile</source>
        <translation>采集板帧配置</translation>
    </message>
    <message>
        <source>%1 (SHA-256 %2)</source>
        <translation>%1（SHA-256 %2）</translation>
    </message>
    <message>
        <source>built-in frame</source>
        <translation>内置帧格式</translation>
    </message>
    <message>
        <source>Turntable profile</source>
        <translation>转台配置</translation>
    </message>
    <message>
        <source>built-in line protocol</source>
        <translation>内置文本行协议</translation>
    </message>
</context>
<context>
    <name>nf::runs::OrientationJob</name>
    <message>
        <source>no job is open</source>
        <translation>没有打开的定向项目</translation>
    </message>
    <message>
        <source>the archive changed since job %1 was opened: open the job again</source>
        <translation>项目 %1 打开后存档已更换：请重新打开该项目</translation>
    </message>
    <message>
        <source>the job needs a name</source>
        <translation>项目需要名称</translation>
    </message>
    <message>
        <source>the job&apos;s name is longer than 64 bytes</source>
        <translation>项目名称超过 64 字节</translation>
    </message>
    <message>
        <source>β must be an angle in [0°, 360°)</source>
        <translation>β 必须是 [0°, 360°) 内的角度</translation>
    </message>
    <message>
        <source>β&apos;s σ must be a finite angle from 0 to below 1°</source>
        <translation>β 的 σ 必须是 0 至小于 1° 的有限角度</translation>
    </message>
    <message>
        <source>the run&apos;s duration must be a finite number of seconds</source>
        <translation>测回时长必须是有限的秒数</translation>
    </message>
    <message>
        <source>the job has no line to measure: %1</source>
        <translation>项目中没有可观测的边：%1</translation>
    </message>
    <message>
        <source>the procedure is complete: name the line to file the run on</source>
        <translation>观测程序已完成：请指定该测回所属的边</translation>
    </message>
    <message>
        <source>the job has no line &quot;%1&quot;</source>
        <translation>项目中没有边“%1”</translation>
    </message>
    <message>
        <source>rejecting run %1 needs a reason</source>
        <translation>剔除测回 %1 需要说明理由</translation>
    </message>
</context>
<context>
    <name>nf::runs::StationPosition</name>
    <message>
        <source>station %1: %2</source>
        <translation>测站 %1：%2</translation>
    </message>
    <message>
        <source>give the position as latitude/longitude or as grid coordinates, not both</source>
        <translation>位置请给出经纬度或平面坐标，不能同时给出</translation>
    </message>
    <message>
        <source>grid coordinates need both easting and northing</source>
        <translation>平面坐标需要同时给出东坐标和北坐标</translation>
    </message>
    <message>
        <source>grid coordinates need their CRS or central meridian</source>
        <translation>平面坐标需要给出其坐标系或中央子午线</translation>
    </message>
    <message>
        <source>the meridian convergence is computed from the grid: do not give it as well</source>
        <translation>子午线收敛角由坐标系计算：请勿同时给出</translation>
    </message>
    <message>
        <source>a grid without a position gives no convergence</source>
        <translation>只有坐标系而没有位置，无法计算收敛角</translation>
    </message>
</context>
<context>
    <name>nf::ui::AngleField</name>
    <message>
        <source>empty</source>
        <translation>为空</translation>
    </message>
</context>
<context>
    <name>nf::ui::ArchiveBrowser</name>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Read the session list from the archive again</source>
        <translation>重新从存档读取测量列表</translation>
    </message>
    <message>
        <source>Reprocess…</source>
        <translation>重新处理…</translation>
    </message>
    <message>
        <source>Run the estimator again over the selected session&apos;s raw samples with other options</source>
        <translation>用其他选项对所选测量的原始采样重新运行估计器</translation>
    </message>
    <message>
        <source>Delete…</source>
        <translation>删除…</translation>
    </message>
    <message>
        <source>Delete the selected sessions with their results and raw samples</source>
        <translation>删除所选测量及其结果和原始采样</translation>
    </message>
    <message>
        <source>PDF report…</source>
        <translation>PDF 报告…</translation>
    </message>
    <message>
        <source>A PDF report of the selected sessions (several: with a repeatability table)</source>
        <translation>所选测量的 PDF 报告（多个测量时附重复性表）</translation>
    </message>
    <message>
        <source>Sessions CSV…</source>
        <translation>测量 CSV…</translation>
    </message>
    <message>
        <source>One CSV row per selected session with its latest result</source>
        <translation>每个所选测量一行 CSV，含其最新结果</translation>
    </message>
    <message>
        <source>Session JSON…</source>
        <translation>测量 JSON…</translation>
    </message>
    <message>
        <source>The selected session with all its results as JSON</source>
        <translation>以 JSON 导出所选测量及其全部结果</translation>
    </message>
    <message>
        <source>Raw samples CSV…</source>
        <translation>原始采样 CSV…</translation>
    </message>
    <message>
        <source>The raw samples of the selected session as CSV</source>
        <translation>以 CSV 导出所选测量的原始采样</translation>
    </message>
    <message>
        <source>Raw recording (.nfr)…</source>
        <translation>原始记录（.nfr）…</translation>
    </message>
    <message>
        <source>The raw recording of the selected session as a .nfr file</source>
        <translation>以 .nfr 文件导出所选测量的原始记录</translation>
    </message>
    <message>
        <source>Repeatability</source>
        <translation>重复性</translation>
    </message>
    <message>
        <source>Mean, standard deviation and spread of the selected sessions&apos; azimuths</source>
        <translation>所选测量方位角的均值、标准差和极差</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Export the selected sessions: PDF report, CSV, JSON or raw data</source>
        <translation>导出所选测量：PDF 报告、CSV、JSON 或原始数据</translation>
    </message>
    <message>
        <source>Azimuth convergence (minus the final value, ±1σ)</source>
        <translation>方位角收敛（减去最终值，±1σ）</translation>
    </message>
    <message>
        <source>±1σ</source>
        <translation>±1σ</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>方位角</translation>
    </message>
    <message>
        <source>Residual rate (1 s means)</source>
        <translation>残差角速度（1 s 均值）</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>residual (°/h)</source>
        <translation>残差 (°/h)</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>&lt;p&gt;Select a session to see its details.&lt;/p&gt;</source>
        <translation>&lt;p&gt;选择一个测量以查看详情。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Δ azimuth (%1)</source>
        <translation>Δ 方位角 (%1)</translation>
    </message>
    <message>
        <source>unnamed</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>存档</translation>
    </message>
    <message>
        <source>The session list cannot be read: %1</source>
        <translation>无法读取测量列表：%1</translation>
    </message>
    <message numerus="yes">
        <source>&lt;p&gt;%n sessions selected.&lt;/p&gt;</source>
        <translation>
            <numerusform>&lt;p&gt;已选择 %n 个测量。&lt;/p&gt;</numerusform>
        </translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>测量 %1</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>站点</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测站</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>结束</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>Raw samples</source>
        <translation>原始采样</translation>
    </message>
    <message>
        <source>%1 s at %2 °/s</source>
        <translation>%1 s，%2 °/s</translation>
    </message>
    <message>
        <source>, reversal</source>
        <translation>，正反转</translation>
    </message>
    <message>
        <source>, whole turns</source>
        <translation>，整圈</translation>
    </message>
    <message>
        <source>, compensated</source>
        <translation>，已补偿</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>测量方案</translation>
    </message>
    <message>
        <source>Gyro tilt θ</source>
        <translation>陀螺倾角 θ</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>%1 (SHA-256 %2…)</source>
        <translation>%1（SHA-256 %2…）</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>Acquisition board</source>
        <translation>采集板</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>No result.</source>
        <translation>无结果。</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Azimuth</source>
        <translation>方位角</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Compensated</source>
        <translation>已补偿</translation>
    </message>
    <message>
        <source>Earth-rate ratio</source>
        <translation>地球自转角速度比</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>圈数</translation>
    </message>
    <message>
        <source>Options</source>
        <translation>选项</translation>
    </message>
    <message>
        <source>whole turns</source>
        <translation>整圈</translation>
    </message>
    <message>
        <source>drift</source>
        <translation>漂移</translation>
    </message>
    <message>
        <source>no bias term</source>
        <translation>无零偏项</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>uncompensated %1</source>
        <translation>未补偿 %1</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>No plots: %1</source>
        <translation>无曲线：%1</translation>
    </message>
    <message>
        <source>No archive is open.</source>
        <translation>未打开存档。</translation>
    </message>
    <message>
        <source>Select at least two sessions with a result.</source>
        <translation>请至少选择两个有结果的测量。</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Repeatability&lt;/b&gt; of %n sessions: mean %1, standard deviation %2, spread %3</source>
        <translation>
            <numerusform>%n 个测量的&lt;b&gt;重复性&lt;/b&gt;：均值 %1，标准差 %2，极差 %3</numerusform>
        </translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>测量 %1</translation>
    </message>
    <message>
        <source>session %1 (%2, %3)</source>
        <translation>测量 %1（%2，%3）</translation>
    </message>
    <message>
        <source>Reprocess</source>
        <translation>重新处理</translation>
    </message>
    <message>
        <source>No calibration is loaded: load one to compensate the encoder.</source>
        <translation>未加载标定：请加载标定以补偿编码器。</translation>
    </message>
    <message>
        <source>The session was not reprocessed: %1</source>
        <translation>测量未重新处理：%1</translation>
    </message>
    <message>
        <source>Delete %1 with its results and raw samples? This cannot be undone.</source>
        <translation>删除%1及其结果和原始采样？此操作不可撤销。</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n sessions with their results and raw samples? This cannot be undone.</source>
        <translation>
            <numerusform>删除 %n 个测量及其结果和原始采样？此操作不可撤销。</numerusform>
        </translation>
    </message>
    <message>
        <source>Delete sessions</source>
        <translation>删除测量</translation>
    </message>
    <message>
        <source>&lt;p&gt;No archive is open.&lt;/p&gt;</source>
        <translation>&lt;p&gt;未打开存档。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>session %1 (%2)</source>
        <translation>测量 %1（%2）</translation>
    </message>
    <message>
        <source>Loading session %1…</source>
        <translation>正在加载测量 %1…</translation>
    </message>
    <message>
        <source>Session %1 cannot be shown: %2</source>
        <translation>无法显示测量 %1：%2</translation>
    </message>
    <message>
        <source>Filter: station, site, notes, state, instrument</source>
        <translation>筛选：测站、站点、备注、状态、仪器</translation>
    </message>
    <message>
        <source>Show only the sessions whose station, site, notes, state or instrument contain this text</source>
        <translation>只显示测站、站点、备注、状态或仪器包含此文本的测量</translation>
    </message>
    <message>
        <source>Read only: sessions cannot be reprocessed or deleted here</source>
        <translation>只读：此处不能重新处理或删除测量</translation>
    </message>
    <message>
        <source>This archive is opened read-only (an office archive, or a file you may not write): browse, show and export only</source>
        <translation>此档案以只读方式打开（办公室档案，或您无权写入的文件）：只能浏览、查看和导出</translation>
    </message>
    <message>
        <source>All states</source>
        <translation>所有状态</translation>
    </message>
    <message>
        <source>All kinds</source>
        <translation>所有类型</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>Simulator</source>
        <translation>模拟器</translation>
    </message>
    <message>
        <source>Show only the sessions in this state</source>
        <translation>只显示处于此状态的测量</translation>
    </message>
    <message>
        <source>Show only the sessions measured on an instrument, or only the simulated ones</source>
        <translation>只显示在仪器上测得的测量，或只显示模拟的测量</translation>
    </message>
    <message>
        <source>Sessions: %1</source>
        <translation>测量：%1</translation>
    </message>
    <message>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <source>Show only the sessions started on this day or later (local time)</source>
        <translation>只显示在此日或之后开始的测量（本地时间）</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Show only the sessions started on this day or earlier (local time)</source>
        <translation>只显示在此日或之前开始的测量（本地时间）</translation>
    </message>
    <message>
        <source>The date range cannot be used: %1</source>
        <translation>日期范围无法使用：%1</translation>
    </message>
</context>
<context>
    <name>nf::ui::CalibrationDialog</name>
    <message>
        <source>Measured points</source>
        <translation>实测点</translation>
    </message>
    <message>
        <source>Harmonic series</source>
        <translation>谐波级数</translation>
    </message>
    <message>
        <source>Predicted bias</source>
        <translation>预测偏差</translation>
    </message>
    <message>
        <source>Calibration files (*.json *.csv)</source>
        <translation>标定文件 (*.json *.csv)</translation>
    </message>
    <message>
        <source>JSON calibration (*.json)</source>
        <translation>JSON 标定 (*.json)</translation>
    </message>
    <message>
        <source>CSV error curve (*.csv)</source>
        <translation>CSV 误差曲线 (*.csv)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <source>Load calibration</source>
        <translation>加载标定</translation>
    </message>
    <message>
        <source>The previous calibration (%1) stays loaded.</source>
        <translation>之前的标定（%1）保持加载。</translation>
    </message>
    <message>
        <source>No calibration is loaded.</source>
        <translation>未加载标定。</translation>
    </message>
    <message>
        <source>Not loaded: %1</source>
        <translation>未加载：%1</translation>
    </message>
    <message>
        <source>Calibration not loaded</source>
        <translation>标定未加载</translation>
    </message>
    <message>
        <source>latitude %1, tilt %2, table rate %3 °/s</source>
        <translation>纬度 %1，倾角 %2，转台转速 %3 °/s</translation>
    </message>
    <message>
        <source>No calibration loaded. Choose a JSON calibration file or a CSV error curve.</source>
        <translation>未加载标定。请选择 JSON 标定文件或 CSV 误差曲线。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Turntable:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;转台：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Date:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;日期：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未给出</translation>
    </message>
    <message>
        <source>&lt;b&gt;Source:&lt;/b&gt; CSV error curve, %1 points, fitted with %2 harmonics</source>
        <translation>&lt;b&gt;来源：&lt;/b&gt;CSV 误差曲线，%1 个点，以 %2 阶谐波拟合</translation>
    </message>
    <message>
        <source>&lt;b&gt;Fit:&lt;/b&gt; rms residual %1″, largest %2″</source>
        <translation>&lt;b&gt;拟合：&lt;/b&gt;残差均方根 %1″，最大 %2″</translation>
    </message>
    <message>
        <source>&lt;b&gt;a0:&lt;/b&gt; %1″</source>
        <translation>&lt;b&gt;a0：&lt;/b&gt;%1″</translation>
    </message>
    <message>
        <source>&lt;b&gt;Source:&lt;/b&gt; JSON calibration file</source>
        <translation>&lt;b&gt;来源：&lt;/b&gt;JSON 标定文件</translation>
    </message>
    <message>
        <source>Azimuth (°)</source>
        <translation>方位角 (°)</translation>
    </message>
    <message>
        <source>Predicted bias (″)</source>
        <translation>预测偏差 (″)</translation>
    </message>
    <message>
        <source>Predicted bias (°)</source>
        <translation>预测偏差 (°)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Largest predicted azimuth bias without compensation:&lt;/b&gt; %1 (%2″) at %3</source>
        <translation>&lt;b&gt;未补偿时预测的最大方位角偏差：&lt;/b&gt;%1（%2″），位于 %3</translation>
    </message>
    <message>
        <source>&lt;b&gt;Predicted bias:&lt;/b&gt; not available (%1)</source>
        <translation>&lt;b&gt;预测偏差：&lt;/b&gt;不可用（%1）</translation>
    </message>
    <message>
        <source>&amp;File:</source>
        <translation>文件(&amp;F)：</translation>
    </message>
    <message>
        <source>No file chosen</source>
        <translation>未选择文件</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>浏览(&amp;B)…</translation>
    </message>
    <message>
        <source>Choose a calibration file (JSON) or a measured error curve (CSV: angle in degrees, error in arcsec)</source>
        <translation>选择标定文件（JSON）或实测误差曲线（CSV：角度单位为度，误差单位为角秒）</translation>
    </message>
    <message>
        <source>CSV fit &amp;order:</source>
        <translation>CSV 拟合阶数(&amp;O)：</translation>
    </message>
    <message>
        <source>Number of harmonics fitted to a CSV error curve (the paper&apos;s turntable needs 5)</source>
        <translation>对 CSV 误差曲线拟合的谐波阶数（论文中的转台需要 5 阶）</translation>
    </message>
    <message>
        <source>Angle-measurement error f(α)</source>
        <translation>测角误差 f(α)</translation>
    </message>
    <message>
        <source>Table angle α (°)</source>
        <translation>转台角度 α (°)</translation>
    </message>
    <message>
        <source>Error (″)</source>
        <translation>误差 (″)</translation>
    </message>
    <message>
        <source>Predicted azimuth bias at this site</source>
        <translation>本站点的预测方位角偏差</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>sin (″)</source>
        <translation>sin (″)</translation>
    </message>
    <message>
        <source>cos (″)</source>
        <translation>cos (″)</translation>
    </message>
    <message>
        <source>Amplitude (″)</source>
        <translation>幅值 (″)</translation>
    </message>
    <message>
        <source>Phase (°)</source>
        <translation>相位 (°)</translation>
    </message>
    <message>
        <source>Use this calibration</source>
        <translation>使用此标定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>nf::ui::CalibrationWizard</name>
    <message>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Preparing the instrument</source>
        <translation>正在准备仪器</translation>
    </message>
    <message>
        <source>Spinning up</source>
        <translation>转台加速</translation>
    </message>
    <message>
        <source>Waiting for a steady rate</source>
        <translation>等待转速稳定</translation>
    </message>
    <message>
        <source>Recording whole turns</source>
        <translation>正在记录整圈</translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation>换向中</translation>
    </message>
    <message>
        <source>Spinning down</source>
        <translation>转台减速</translation>
    </message>
    <message>
        <source>Fitting the harmonics</source>
        <translation>正在拟合谐波</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>Calibrate turntable</source>
        <translation>标定转台</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Archive: %1</source>
        <translation>存档：%1</translation>
    </message>
    <message>
        <source>Calibration parameters</source>
        <translation>标定参数</translation>
    </message>
    <message>
        <source>The table turns whole turns clockwise, then counter-clockwise; the gyro measures the encoder&apos;s periodic error. Keep the instrument still and level.</source>
        <translation>转台先顺时针、再逆时针转过整圈；由陀螺测量编码器的周期性误差。请保持仪器静止且水平。</translation>
    </message>
    <message>
        <source> turns</source>
        <translation> 圈</translation>
    </message>
    <message>
        <source>Turns per direction:</source>
        <translation>每个方向圈数：</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Table rate:</source>
        <translation>转台转速：</translation>
    </message>
    <message>
        <source>Harmonic order:</source>
        <translation>谐波阶数：</translation>
    </message>
    <message>
        <source> ″</source>
        <translation> ″</translation>
    </message>
    <message>
        <source>Warn when the first harmonic&apos;s standard error would leave more azimuth bias than this (1σ) on a north-finding session</source>
        <translation>当一次谐波的标准误差在寻北测量中留下的方位角偏差（1σ）超过此值时发出警告</translation>
    </message>
    <message>
        <source>Bias limit:</source>
        <translation>偏差限值：</translation>
    </message>
    <message>
        <source>Turntable name:</source>
        <translation>转台名称：</translation>
    </message>
    <message>
        <source>Use the recommendation</source>
        <translation>采用推荐值</translation>
    </message>
    <message>
        <source>Calibrating</source>
        <translation>标定中</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在开始…</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Stop the table and end the calibration; the recorded runs stay in the archive</source>
        <translation>停止转台并结束标定；已记录的运行保留在存档中</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Fitted encoder error f(α)</source>
        <translation>拟合的编码器误差 f(α)</translation>
    </message>
    <message>
        <source>Table angle (°)</source>
        <translation>转台角度 (°)</translation>
    </message>
    <message>
        <source>Error (″)</source>
        <translation>误差 (″)</translation>
    </message>
    <message>
        <source>±1σ</source>
        <translation>±1σ</translation>
    </message>
    <message>
        <source>Fitted</source>
        <translation>拟合值</translation>
    </message>
    <message>
        <source>Observed (binned)</source>
        <translation>观测值（分箱）</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Observed − fitted</source>
        <translation>观测值 − 拟合值</translation>
    </message>
    <message>
        <source>New − loaded calibration</source>
        <translation>新标定 − 已加载标定</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>sin (″, ±1σ)</source>
        <translation>sin (″, ±1σ)</translation>
    </message>
    <message>
        <source>cos (″, ±1σ)</source>
        <translation>cos (″, ±1σ)</translation>
    </message>
    <message>
        <source>Amplitude (″)</source>
        <translation>幅值 (″)</translation>
    </message>
    <message>
        <source>Save the calibration</source>
        <translation>保存标定</translation>
    </message>
    <message>
        <source>The file carries the harmonics with their standard errors, the procedure and the archive sessions of both runs.</source>
        <translation>文件包含各次谐波及其标准误差、标定过程以及两次运行在存档中的记录。</translation>
    </message>
    <message>
        <source>calibration file (.json)</source>
        <translation>标定文件（.json）</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Load it as the current calibration</source>
        <translation>将其加载为当前标定</translation>
    </message>
    <message>
        <source>The instrument profile has no gyro noise figure: no recommendation. Planned: %1 s per direction.</source>
        <translation>仪器参数中没有陀螺噪声指标：无法给出推荐。计划：每个方向 %1 s。</translation>
    </message>
    <message>
        <source>Recommended for a gyro of %1 °/√h and a first-harmonic bias of %2″ (1σ): %3 s per direction (%4 turns). Planned: %5 s per direction.</source>
        <translation>对于 %1 °/√h 的陀螺和 %2″（1σ）的一次谐波偏差，推荐：每个方向 %3 s（%4 圈）。计划：每个方向 %5 s。</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>无法开始：%1</translation>
    </message>
    <message>
        <source>Aborting: stopping the table…</source>
        <translation>正在中止：停止转台…</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>first direction</source>
        <translation>第一个方向</translation>
    </message>
    <message>
        <source>second direction</source>
        <translation>第二个方向</translation>
    </message>
    <message>
        <source>Run %1 of 2 (%2): %3 of %4 turns</source>
        <translation>第 %1 次运行，共 2 次（%2）：%3 / %4 圈</translation>
    </message>
    <message>
        <source>Done: the fit is ready. Press Next to see it.</source>
        <translation>完成：拟合已就绪。按“下一步”查看。</translation>
    </message>
    <message>
        <source>No calibration: %1</source>
        <translation>无标定：%1</translation>
    </message>
    <message>
        <source>%1: %2. The recorded runs are kept in the archive.</source>
        <translation>%1：%2。已记录的运行保留在存档中。</translation>
    </message>
    <message>
        <source>Residuals, and the difference from the loaded calibration</source>
        <translation>残差，以及与已加载标定的差值</translation>
    </message>
    <message>
        <source>%1 turns CW, %2 turns CCW at %3 °/s.
Uncompensated, this error would bias north-finding by up to %4°.
Bias left by the first harmonic&apos;s standard error: %5″ (1σ).
Earth-rate ratio %6, residual rms %7″, gyro noise found %8 °/√h.</source>
        <translation>以 %3 °/s 顺时针 %1 圈、逆时针 %2 圈。
若不补偿，此误差会使寻北结果偏差最多 %4°。
一次谐波标准误差留下的偏差：%5″（1σ）。
地球自转角速度比 %6，残差均方根 %7″，测得陀螺噪声 %8 °/√h。</translation>
    </message>
    <message>
        <source>Against the loaded calibration %1: rms difference %2″, largest %3″; the predicted azimuth bias changes by up to %4″.</source>
        <translation>与已加载标定 %1 相比：差值均方根 %2″，最大 %3″；预测方位角偏差最多变化 %4″。</translation>
    </message>
    <message>
        <source>No calibration is loaded: nothing to compare with.</source>
        <translation>未加载标定：没有可比较的对象。</translation>
    </message>
    <message>
        <source>Warning: the first harmonic&apos;s standard error leaves %1″ of azimuth bias (1σ), above the limit of %2″. Calibrate with more turns.</source>
        <translation>警告：一次谐波的标准误差留下 %1″ 的方位角偏差（1σ），超过限值 %2″。请用更多圈数标定。</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>There is no valid calibration to save.</source>
        <translation>没有可保存的有效标定。</translation>
    </message>
    <message>
        <source>Choose a file to save the calibration to.</source>
        <translation>请选择保存标定的文件。</translation>
    </message>
    <message>
        <source>Cannot save the calibration: %1</source>
        <translation>无法保存标定：%1</translation>
    </message>
    <message>
        <source>Save calibration</source>
        <translation>保存标定</translation>
    </message>
    <message>
        <source>Calibration files (*.json)</source>
        <translation>标定文件 (*.json)</translation>
    </message>
</context>
<context>
    <name>nf::ui::CharacteriseDialog</name>
    <message>
        <source>Cancelled: nothing was changed.</source>
        <translation>已取消：未作任何更改。</translation>
    </message>
    <message>
        <source>Nothing to store: characterise a recording first.</source>
        <translation>没有可保存的内容：请先对记录进行表征。</translation>
    </message>
    <message>
        <source>The figures were not stored: %1</source>
        <translation>指标未保存：%1</translation>
    </message>
    <message>
        <source>Not characterised: the typed ARW counts (Tools ▸ Characterise gyro… measures it).</source>
        <translation>未表征：采用手动输入的 ARW（“工具 ▸ 陀螺表征…”可测量它）。</translation>
    </message>
    <message>
        <source>Characterised on %1 from %2 (SHA-256): ARW %3 °/√h, bias instability %4 °/h, rate random walk %5 °/h/√s. The measured ARW replaces the typed one.</source>
        <translation>于 %1 由 %2（SHA-256）表征：ARW %3 °/√h，零偏不稳定性 %4 °/h，速率随机游走 %5 °/h/√s。测得的 ARW 取代手动输入的值。</translation>
    </message>
    <message>
        <source>Recordings to characterise</source>
        <translation>待表征的记录</translation>
    </message>
    <message>
        <source>Recordings (*.nfr *.csv);;All files (*)</source>
        <translation>记录 (*.nfr *.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>95 % 区间</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>说明</translation>
    </message>
    <message>
        <source>Angle random walk</source>
        <translation>角度随机游走</translation>
    </message>
    <message>
        <source>°/√h</source>
        <translation>°/√h</translation>
    </message>
    <message>
        <source>Bias instability</source>
        <translation>零偏不稳定性</translation>
    </message>
    <message>
        <source>°/h</source>
        <translation>°/h</translation>
    </message>
    <message>
        <source>Rate random walk</source>
        <translation>速率随机游走</translation>
    </message>
    <message>
        <source>°/h/√s</source>
        <translation>°/h/√s</translation>
    </message>
    <message>
        <source>resolved</source>
        <translation>已分辨</translation>
    </message>
    <message>
        <source>not seen in this recording: the fit dropped this term</source>
        <translation>本记录中未见此项：拟合已舍去该项</translation>
    </message>
    <message>
        <source>not resolved by this recording: the upper bound counts</source>
        <translation>本记录未能分辨：采用其上限</translation>
    </message>
    <message>
        <source>Add one or more long recordings of the gyro (static, or on the turning table).</source>
        <translation>添加一个或多个较长的陀螺记录（静止或在转台转动时）。</translation>
    </message>
    <message>
        <source>Stored in the instrument profile.</source>
        <translation>已保存到仪器配置。</translation>
    </message>
    <message>
        <source>Averaging time τ (s)</source>
        <translation>平均时间 τ (s)</translation>
    </message>
    <message>
        <source>Allan deviation (°/h)</source>
        <translation>阿伦标准差 (°/h)</translation>
    </message>
    <message>
        <source>95 % confidence</source>
        <translation>95 % 置信区间</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>阿伦标准差</translation>
    </message>
    <message>
        <source>ARW fit (slope −½)</source>
        <translation>ARW 拟合（斜率 −½）</translation>
    </message>
    <message>
        <source>Bias instability fit (floor)</source>
        <translation>零偏不稳定性拟合（平底）</translation>
    </message>
    <message>
        <source>Rate random walk fit (slope +½)</source>
        <translation>速率随机游走拟合（斜率 +½）</translation>
    </message>
    <message>
        <source>Characterise gyro</source>
        <translation>陀螺表征</translation>
    </message>
    <message>
        <source>Add recordings…</source>
        <translation>添加记录…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <source>Characterise</source>
        <translation>表征</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Store in instrument profile</source>
        <translation>保存到仪器配置</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>The archive cannot be read: %1</source>
        <translation>无法读取存档：%1</translation>
    </message>
    <message>
        <source>The archive holds no session to characterise.</source>
        <translation>存档中没有可用于特性测定的会话。</translation>
    </message>
    <message>
        <source>Characterise an archived session</source>
        <translation>测定存档会话的陀螺特性</translation>
    </message>
    <message>
        <source>The session&apos;s raw samples are read from the archive (%1); the archive is not changed.</source>
        <translation>从存档（%1）读取该会话的原始采样；存档不会被修改。</translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s)</source>
        <translation>
            <numerusform>%n 个记录</numerusform>
        </translation>
    </message>
    <message>
        <source>%1, %2 s; SHA-256 %3</source>
        <translation>%1，%2 s；SHA-256 %3</translation>
    </message>
    <message>
        <source>The gyro&apos;s Allan deviation (IEEE Std 952) from long recordings, static or on the turning table (the table and Earth-rate terms are removed), or from a session of the archive. A CSV recording is read with the instrument profile at the default site. The fitted figures can be stored in the instrument profile: the planner, the error budget and the estimator&apos;s fallback then use them.</source>
        <translation>由较长的记录（静止或在转台转动时；转台项和地球自转项先被去除）或存档中的会话计算陀螺的阿伦标准差（IEEE Std 952）。CSV 记录按仪器配置和默认站点读取。拟合的指标可保存到仪器配置中，之后规划、误差预算和估计器的后备值都将使用它们。</translation>
    </message>
    <message>
        <source>From archive…</source>
        <translation>从存档…</translation>
    </message>
</context>
<context>
    <name>nf::ui::ConnectionDialog</name>
    <message>
        <source>Connect the instrument</source>
        <translation>连接仪器</translation>
    </message>
    <message>
        <source>Instrument on serial ports</source>
        <translation>串口上的仪器</translation>
    </message>
    <message>
        <source>Simulator (no hardware needed)</source>
        <translation>模拟器（无需硬件）</translation>
    </message>
    <message>
        <source>Serial ports</source>
        <translation>串口</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0, or a path such as /dev/pts/3</source>
        <translation>/dev/ttyUSB0，或 /dev/pts/3 之类的路径</translation>
    </message>
    <message>
        <source>Turntable controller:</source>
        <translation>转台控制器：</translation>
    </message>
    <message>
        <source>Turntable baud rate:</source>
        <translation>转台波特率：</translation>
    </message>
    <message>
        <source>Gyro acquisition board:</source>
        <translation>陀螺采集板：</translation>
    </message>
    <message>
        <source>Gyro baud rate:</source>
        <translation>陀螺波特率：</translation>
    </message>
    <message>
        <source>1 kHz sample frames need at least 460800 baud.</source>
        <translation>1 kHz 采样帧至少需要 460800 波特。</translation>
    </message>
    <message>
        <source>Simulated instrument</source>
        <translation>模拟仪器</translation>
    </message>
    <message>
        <source>%1× real time</source>
        <translation>%1× 实时</translation>
    </message>
    <message>
        <source>True azimuth:</source>
        <translation>真方位角：</translation>
    </message>
    <message>
        <source>Gyro noise (ARW):</source>
        <translation>陀螺噪声（角随机游走）：</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>速度：</translation>
    </message>
    <message>
        <source>Faster than real time for demonstrations; sessions keep their board-time length.</source>
        <translation>演示时可快于实时；测量按采集板时间保持其时长。</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Choose or type the turntable&apos;s port.</source>
        <translation>请选择或输入转台的端口。</translation>
    </message>
    <message>
        <source>Choose or type the gyro board&apos;s port.</source>
        <translation>请选择或输入陀螺采集板的端口。</translation>
    </message>
    <message>
        <source>The turntable and the gyro board need two different ports.</source>
        <translation>转台和陀螺采集板需要使用两个不同的端口。</translation>
    </message>
    <message>
        <source>Turntable baud rate: not a valid number.</source>
        <translation>转台波特率：不是有效的数字。</translation>
    </message>
    <message>
        <source>Gyro baud rate: not a valid number.</source>
        <translation>陀螺波特率：不是有效的数字。</translation>
    </message>
    <message>
        <source>The paper&apos;s turntable (eq. 12 angle error, up to about 1° of azimuth bias uncompensated); loads its calibration and compensates</source>
        <translation>论文中的转台（式 12 角度误差，未补偿时方位角偏差最大约 1°）；加载其标定并补偿</translation>
    </message>
    <message>
        <source>Device profiles</source>
        <translation>设备配置文件</translation>
    </message>
    <message>
        <source>File…</source>
        <translation>文件…</translation>
    </message>
    <message>
        <source>Built-in</source>
        <translation>内置</translation>
    </message>
    <message>
        <source>Gyro board frames:</source>
        <translation>陀螺采集板帧格式：</translation>
    </message>
    <message>
        <source>Frame profile of the acquisition board</source>
        <translation>采集板的帧配置文件</translation>
    </message>
    <message>
        <source>Device profile of the turntable controller</source>
        <translation>转台控制器的设备配置文件</translation>
    </message>
    <message>
        <source>Test connection</source>
        <translation>测试连接</translation>
    </message>
    <message>
        <source>Open the ports, read the board for two seconds without moving the table, and show what arrived.</source>
        <translation>打开端口，在不转动转台的情况下读取采集板两秒，并显示收到的内容。</translation>
    </message>
    <message>
        <source>Profiles (*.json);;All files (*)</source>
        <translation>配置文件 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Built-in frame (docs/protocol.md)</source>
        <translation>内置帧格式（docs/protocol.md）</translation>
    </message>
    <message>
        <source>%1 — %2 (SHA-256 %3…)</source>
        <translation>%1 — %2（SHA-256 %3…）</translation>
    </message>
    <message>
        <source>Built-in line protocol (docs/protocol.md)</source>
        <translation>内置文本行协议（docs/protocol.md）</translation>
    </message>
    <message>
        <source>Reading the devices…</source>
        <translation>正在读取设备…</translation>
    </message>
    <message>
        <source>Board: %1</source>
        <translation>采集板：%1</translation>
    </message>
    <message>
        <source>%1 frames in %2 s: %3 frames/s; %4 CRC errors, %5 frames lost, %6 resyncs</source>
        <translation>%2 秒内 %1 帧：%3 帧/秒；CRC 错误 %4 个，丢失 %5 帧，重新同步 %6 次</translation>
    </message>
    <message>
        <source>No sample frame decoded.</source>
        <translation>未解码到采样帧。</translation>
    </message>
    <message>
        <source>Last frame: %1</source>
        <translation>最后一帧：%1</translation>
    </message>
    <message>
        <source>Board: not connected.</source>
        <translation>采集板：未连接。</translation>
    </message>
    <message>
        <source>Turntable: %1, %2</source>
        <translation>转台：%1，%2</translation>
    </message>
    <message>
        <source>%1 at %2 °/s</source>
        <translation>%1，%2 °/s</translation>
    </message>
    <message>
        <source>no status reply</source>
        <translation>无状态应答</translation>
    </message>
    <message>
        <source>Turntable: not connected.</source>
        <translation>转台：未连接。</translation>
    </message>
</context>
<context>
    <name>nf::ui::ErrorBudgetView</name>
    <message>
        <source>Angle random walk (Cramér–Rao)</source>
        <translation>角随机游走（克拉美-罗界）</translation>
    </message>
    <message>
        <source>Pulse and encoder quantisation</source>
        <translation>脉冲与编码器量化</translation>
    </message>
    <message>
        <source>Encoder periodic error</source>
        <translation>编码器周期性误差</translation>
    </message>
    <message>
        <source>Encoder random error</source>
        <translation>编码器随机误差</translation>
    </message>
    <message>
        <source>Table rate ripple</source>
        <translation>转台转速波动</translation>
    </message>
    <message>
        <source>Encoder/gyro latency</source>
        <translation>编码器/陀螺延迟</translation>
    </message>
    <message>
        <source>Level tilt of the rotation axis</source>
        <translation>旋转轴水平倾角</translation>
    </message>
    <message>
        <source>Bias instability</source>
        <translation>零偏不稳定性</translation>
    </message>
    <message>
        <source>Rate random walk</source>
        <translation>速率随机游走</translation>
    </message>
    <message>
        <source>Total (root sum of squares)</source>
        <translation>合计（平方和根）</translation>
    </message>
    <message>
        <source>Error budget</source>
        <translation>误差预算</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>时长：</translation>
    </message>
    <message>
        <source>Table rate:</source>
        <translation>转台转速：</translation>
    </message>
    <message>
        <source>Reversal (CW then CCW, combined)</source>
        <translation>正反转（先顺时针后逆时针，合并解算）</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>σ (1σ, ″)</source>
        <translation>σ (1σ, ″)</translation>
    </message>
    <message>
        <source>Bias (″)</source>
        <translation>偏差 (″)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 °/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>Expected azimuth error: σ %1″ (1σ) random, up to %2″ systematic, %3″ combined.</source>
        <translation>预期方位角误差：随机 σ %1″（1σ），系统误差最多 %2″，合成 %3″。</translation>
    </message>
</context>
<context>
    <name>nf::ui::ExportDialogs</name>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF 报告 (*.pdf)</translation>
    </message>
    <message>
        <source>Sessions as CSV (*.csv)</source>
        <translation>测量 CSV (*.csv)</translation>
    </message>
    <message>
        <source>Session as JSON (*.json)</source>
        <translation>测量 JSON (*.json)</translation>
    </message>
    <message>
        <source>Raw samples as CSV (*.csv)</source>
        <translation>原始采样 CSV (*.csv)</translation>
    </message>
    <message>
        <source>Raw recording (*.nfr)</source>
        <translation>原始记录 (*.nfr)</translation>
    </message>
    <message>
        <source>Export PDF report</source>
        <translation>导出 PDF 报告</translation>
    </message>
    <message>
        <source>Export sessions as CSV</source>
        <translation>导出测量为 CSV</translation>
    </message>
    <message>
        <source>Export session as JSON</source>
        <translation>导出测量为 JSON</translation>
    </message>
    <message>
        <source>Export raw samples as CSV</source>
        <translation>导出原始采样为 CSV</translation>
    </message>
    <message>
        <source>Export raw recording</source>
        <translation>导出原始记录</translation>
    </message>
    <message>
        <source>Select the sessions to export first.</source>
        <translation>请先选择要导出的测量。</translation>
    </message>
    <message numerus="yes">
        <source>This export takes one session, but %n are selected.</source>
        <translation>
            <numerusform>此导出只针对一个测量，但选择了 %n 个。</numerusform>
        </translation>
    </message>
    <message>
        <source>No file name given.</source>
        <translation>未给出文件名。</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
</context>
<context>
    <name>nf::ui::GnssPositionDialog</name>
    <message>
        <source>Position from GNSS</source>
        <translation>GNSS 定位</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0, or a path such as /dev/pts/3</source>
        <translation>/dev/ttyUSB0，或 /dev/pts/3 之类的路径</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>打开(&amp;O)</translation>
    </message>
    <message>
        <source>Receiver &amp;port:</source>
        <translation>接收机端口(&amp;P)：</translation>
    </message>
    <message>
        <source>&amp;Baud rate:</source>
        <translation>波特率(&amp;B)：</translation>
    </message>
    <message>
        <source>Fix quality:</source>
        <translation>定位质量：</translation>
    </message>
    <message>
        <source>Satellites in use:</source>
        <translation>使用卫星数：</translation>
    </message>
    <message>
        <source>HDOP:</source>
        <translation>HDOP：</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>纬度：</translation>
    </message>
    <message>
        <source>Longitude:</source>
        <translation>经度：</translation>
    </message>
    <message>
        <source>Height:</source>
        <translation>高程：</translation>
    </message>
    <message>
        <source>Fix age:</source>
        <translation>定位时延：</translation>
    </message>
    <message>
        <source>Refused:</source>
        <translation>已拒收：</translation>
    </message>
    <message>
        <source>&amp;Accept position</source>
        <translation>采用此位置(&amp;A)</translation>
    </message>
    <message>
        <source>Enter the receiver&apos;s serial port.</source>
        <translation>请输入接收机的串口。</translation>
    </message>
    <message>
        <source>Baud rate: &apos;%1&apos; is not a positive whole number.</source>
        <translation>波特率：“%1”不是正整数。</translation>
    </message>
    <message>
        <source>Cannot open the receiver: %1</source>
        <translation>无法打开接收机：%1</translation>
    </message>
    <message>
        <source>The receiver was lost: %1</source>
        <translation>接收机连接已断开：%1</translation>
    </message>
    <message>
        <source>Reading %1 …</source>
        <translation>正在读取 %1 …</translation>
    </message>
    <message>
        <source>no fix</source>
        <translation>未定位</translation>
    </message>
    <message>
        <source>GPS fix</source>
        <translation>GPS 定位</translation>
    </message>
    <message>
        <source>differential GPS fix</source>
        <translation>差分 GPS 定位</translation>
    </message>
    <message>
        <source>PPS fix</source>
        <translation>PPS 定位</translation>
    </message>
    <message>
        <source>RTK fixed</source>
        <translation>RTK 固定解</translation>
    </message>
    <message>
        <source>RTK float</source>
        <translation>RTK 浮点解</translation>
    </message>
    <message>
        <source>estimated (dead reckoning): not a fix</source>
        <translation>估算（航位推算）：不是定位解</translation>
    </message>
    <message>
        <source>manual input: not a fix</source>
        <translation>手动输入：不是定位解</translation>
    </message>
    <message>
        <source>simulation mode: not a fix</source>
        <translation>模拟模式：不是定位解</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>waiting for GGA sentences</source>
        <translation>正在等待 GGA 语句</translation>
    </message>
    <message>
        <source>%1 m ellipsoidal (%2 m above sea level, geoid separation %3 m)</source>
        <translation>椭球高 %1 m（海拔 %2 m，大地水准面差距 %3 m）</translation>
    </message>
    <message>
        <source>%1 m above mean sea level (the receiver sends no geoid separation: the site takes this height)</source>
        <translation>海拔 %1 m（接收机未给出大地水准面差距：站点将采用此高程）</translation>
    </message>
    <message>
        <source>not sent (the site&apos;s height is kept)</source>
        <translation>未给出（保留站点原高程）</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <source>%1 bad checksums, %2 without checksum, %3 over-long, %4 malformed, %5 garbage bytes; last: %6</source>
        <translation>校验和错误 %1 条，无校验和 %2 条，超长 %3 条，格式错误 %4 条，无效字节 %5 个；最近一次：%6</translation>
    </message>
    <message>
        <source>Re&amp;open</source>
        <translation>重新打开(&amp;O)</translation>
    </message>
</context>
<context>
    <name>nf::ui::Help</name>
    <message>
        <source>Manual</source>
        <translation>使用手册</translation>
    </message>
    <message>
        <source>The manual was not found. It was looked for at:
%1</source>
        <translation>未找到使用手册。查找过的位置：
%1</translation>
    </message>
    <message>
        <source>No program to show the manual is set up on this desktop. Open it yourself:
%1</source>
        <translation>此桌面没有可显示手册的程序。请自行打开：
%1</translation>
    </message>
    <message>
        <source>In the live plots the mouse wheel zooms the time axis.</source>
        <translation>在实时曲线中，鼠标滚轮缩放时间轴。</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
</context>
<context>
    <name>nf::ui::JobBetaDialog</name>
    <message>
        <source>Angle to the target</source>
        <translation>至目标的水平角</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>测回</translation>
    </message>
    <message>
        <source>Measured T</source>
        <translation>实测 T</translation>
    </message>
    <message>
        <source>β (reference direction → target, clockwise)</source>
        <translation>β（基准方向 → 目标，顺时针）</translation>
    </message>
    <message>
        <source>σ of β</source>
        <translation>β 的中误差 σ</translation>
    </message>
    <message>
        <source>β: enter the angle to the target.</source>
        <translation>β：请输入至目标的水平角。</translation>
    </message>
    <message>
        <source>β: %1</source>
        <translation>β：%1</translation>
    </message>
    <message>
        <source>σ of β: %1</source>
        <translation>β 的中误差 σ：%1</translation>
    </message>
</context>
<context>
    <name>nf::ui::JobDock</name>
    <message>
        <source>Orientation job</source>
        <translation>定向任务</translation>
    </message>
    <message>
        <source>Grid azimuth</source>
        <translation>坐标方位角</translation>
    </message>
    <message>
        <source>Runs (right-click to reject or accept)</source>
        <translation>测回（右键剔除或恢复）</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Line</source>
        <translation>边</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>组</translation>
    </message>
    <message>
        <source>T</source>
        <translation>T</translation>
    </message>
    <message>
        <source>β</source>
        <translation>β</translation>
    </message>
    <message>
        <source>A_t</source>
        <translation>A_t</translation>
    </message>
    <message>
        <source>α_t</source>
        <translation>α_t</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Decision</source>
        <translation>处理</translation>
    </message>
    <message>
        <source>Flags</source>
        <translation>标记</translation>
    </message>
    <message>
        <source>Instrument constant Δ</source>
        <translation>仪器常数 Δ</translation>
    </message>
    <message>
        <source>Δ before</source>
        <translation>测前 Δ</translation>
    </message>
    <message>
        <source>Δ after</source>
        <translation>测后 Δ</translation>
    </message>
    <message>
        <source>after − before</source>
        <translation>测后 − 测前</translation>
    </message>
    <message>
        <source>mean applied</source>
        <translation>采用的平均值</translation>
    </message>
    <message>
        <source>Tolerance checks</source>
        <translation>限差检核</translation>
    </message>
    <message>
        <source>Stations and lines</source>
        <translation>测站与边</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测站</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Next: %1</source>
        <translation>下一步：%1</translation>
    </message>
    <message>
        <source>No line to orient yet.</source>
        <translation>尚无待定边。</translation>
    </message>
    <message>
        <source>Line %1</source>
        <translation>边 %1</translation>
    </message>
    <message>
        <source>No check yet: it needs two runs or more.</source>
        <translation>尚无检核：至少需要两个测回。</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>超限</translation>
    </message>
    <message>
        <source>%1, %2: %3 (limit %4) %5</source>
        <translation>%1，%2：%3（限差 %4）%5</translation>
    </message>
    <message>
        <source>No station yet.</source>
        <translation>尚无测站。</translation>
    </message>
    <message>
        <source>Reject run %1…</source>
        <translation>剔除测回 %1…</translation>
    </message>
    <message>
        <source>Accept run %1 again</source>
        <translation>恢复测回 %1</translation>
    </message>
    <message>
        <source>Reject run %1</source>
        <translation>剔除测回 %1</translation>
    </message>
    <message>
        <source>Why is this run rejected? (required; the report shows it)</source>
        <translation>剔除此测回的原因？（必填，将写入报告）</translation>
    </message>
</context>
<context>
    <name>nf::ui::JobLineDialog</name>
    <message>
        <source>Add a known edge</source>
        <translation>添加已知边</translation>
    </message>
    <message>
        <source>Add a line to orient</source>
        <translation>添加待定边</translation>
    </message>
    <message>
        <source>Line name</source>
        <translation>边名</translation>
    </message>
    <message>
        <source>Grid azimuth α₀</source>
        <translation>坐标方位角 α₀</translation>
    </message>
    <message>
        <source>σ of α₀</source>
        <translation>α₀ 的中误差 σ</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测站</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>Line name: enter a name.</source>
        <translation>边名：请输入名称。</translation>
    </message>
    <message>
        <source>Grid azimuth α₀: a known edge needs its grid azimuth.</source>
        <translation>坐标方位角 α₀：已知边需要给出坐标方位角。</translation>
    </message>
    <message>
        <source>Grid azimuth α₀: %1</source>
        <translation>坐标方位角 α₀：%1</translation>
    </message>
    <message>
        <source>σ of α₀: %1</source>
        <translation>α₀ 的中误差 σ：%1</translation>
    </message>
</context>
<context>
    <name>nf::ui::JobMenu</name>
    <message>
        <source>Orientation job</source>
        <translation>定向任务</translation>
    </message>
    <message>
        <source>&amp;Job</source>
        <translation>任务(&amp;J)</translation>
    </message>
    <message>
        <source>&amp;New job…</source>
        <translation>新建任务(&amp;N)…</translation>
    </message>
    <message>
        <source>Start an orientation job: known edge, lines to orient, 3-2-3 procedure (Ctrl+Shift+N)</source>
        <translation>新建定向任务：已知边、待定边、3-2-3 程序（Ctrl+Shift+N）</translation>
    </message>
    <message>
        <source>&amp;Open job…</source>
        <translation>打开任务(&amp;O)…</translation>
    </message>
    <message>
        <source>Open an orientation job from the archive (Ctrl+Shift+O)</source>
        <translation>从数据库打开定向任务（Ctrl+Shift+O）</translation>
    </message>
    <message>
        <source>Add &amp;known edge…</source>
        <translation>添加已知边(&amp;K)…</translation>
    </message>
    <message>
        <source>A line of given grid azimuth α₀, for the instrument constant (Ctrl+Shift+K)</source>
        <translation>已知坐标方位角 α₀ 的边，用于求仪器常数（Ctrl+Shift+K）</translation>
    </message>
    <message>
        <source>Add &amp;line to orient…</source>
        <translation>添加待定边(&amp;L)…</translation>
    </message>
    <message>
        <source>A line whose grid azimuth the job finds (Ctrl+Shift+L)</source>
        <translation>由本任务测定坐标方位角的边（Ctrl+Shift+L）</translation>
    </message>
    <message>
        <source>&amp;Export orientation report</source>
        <translation>导出定向报告(&amp;E)</translation>
    </message>
    <message>
        <source>PDF report…</source>
        <translation>PDF 报告…</translation>
    </message>
    <message>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <source>JSON…</source>
        <translation>JSON…</translation>
    </message>
    <message>
        <source>GNU Gama XML…</source>
        <translation>GNU Gama XML…</translation>
    </message>
    <message>
        <source>&amp;Close job</source>
        <translation>关闭任务(&amp;C)</translation>
    </message>
    <message>
        <source>Close the job (it stays in the archive); Find North then works alone (Ctrl+Shift+W)</source>
        <translation>关闭任务（任务仍保存在数据库中）；之后寻北独立进行（Ctrl+Shift+W）</translation>
    </message>
    <message>
        <source>The last job cannot be opened again: %1</source>
        <translation>无法重新打开上次的任务：%1</translation>
    </message>
    <message>
        <source>simulator</source>
        <translation>模拟器</translation>
    </message>
    <message>
        <source>Open job</source>
        <translation>打开任务</translation>
    </message>
    <message>
        <source>The archive holds no orientation job yet: make one with Job ▸ New job…</source>
        <translation>数据库中尚无定向任务：请用“任务 ▸ 新建任务…”创建。</translation>
    </message>
    <message>
        <source>%1 (%2 lines, %3 runs; %4)</source>
        <translation>%1（%2 条边，%3 个测回；%4）</translation>
    </message>
    <message>
        <source>%1 (cannot be read: %2)</source>
        <translation>%1（无法读取：%2）</translation>
    </message>
    <message>
        <source>Orientation jobs in the archive, most recent first:</source>
        <translation>数据库中的定向任务（最近修改的在前）：</translation>
    </message>
    <message>
        <source>Station %1 is in the job already: leave its position empty to use it.</source>
        <translation>测站 %1 已在任务中：如要使用它，请不要填写位置。</translation>
    </message>
    <message>
        <source>%1 ± %2</source>
        <translation>%1 ± %2</translation>
    </message>
    <message>
        <source>refused by the quality checks: %1</source>
        <translation>未通过质量检查：%1</translation>
    </message>
    <message>
        <source>The run was not filed in the job (no β). The session is kept in the archive.</source>
        <translation>此测回未记入任务（未输入 β）。该测量仍保存在数据库中。</translation>
    </message>
    <message>
        <source>No job is open.</source>
        <translation>没有打开的任务。</translation>
    </message>
    <message>
        <source>Export orientation report</source>
        <translation>导出定向报告</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>The orientation report as PDF, in the program&apos;s language (Ctrl+Shift+E)</source>
        <translation>以程序语言导出 PDF 格式的定向报告（Ctrl+Shift+E）</translation>
    </message>
</context>
<context>
    <name>nf::ui::JobNewDialog</name>
    <message>
        <source>New orientation job</source>
        <translation>新建定向任务</translation>
    </message>
    <message>
        <source>Runs on the known edge before, on each edge to orient, on the known edge after</source>
        <translation>已知边测前测回数、每条待定边测回数、已知边测后测回数</translation>
    </message>
    <message>
        <source>15″ class (40″, 10″, 40″, 40″)</source>
        <translation>15″ 级（40″、10″、40″、40″）</translation>
    </message>
    <message>
        <source>25″ class (70″, 15″, 70″, 60″)</source>
        <translation>25″ 级（70″、15″、70″、60″）</translation>
    </message>
    <message>
        <source>custom limits</source>
        <translation>自定义限差</translation>
    </message>
    <message>
        <source>degrees, minutes, seconds</source>
        <translation>度分秒</translation>
    </message>
    <message>
        <source>decimal degrees</source>
        <translation>十进制度</translation>
    </message>
    <message>
        <source>gon (400 per turn)</source>
        <translation>百分度（每周 400）</translation>
    </message>
    <message>
        <source>mil (6400 per turn)</source>
        <translation>密位（每周 6400）</translation>
    </message>
    <message>
        <source>mil (6000 per turn)</source>
        <translation>密位（每周 6000）</translation>
    </message>
    <message>
        <source>Job name</source>
        <translation>任务名称</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>Procedure (before-middle-after)</source>
        <translation>程序（测前-待定边-测后）</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>限差</translation>
    </message>
    <message>
        <source>Unit of the report</source>
        <translation>报告单位</translation>
    </message>
    <message>
        <source>Custom limits</source>
        <translation>自定义限差</translation>
    </message>
    <message>
        <source>Two runs on one edge differ by at most</source>
        <translation>同一边两测回互差不超过</translation>
    </message>
    <message>
        <source>Mean error of an orientation at most</source>
        <translation>一次定向中误差不超过</translation>
    </message>
    <message>
        <source>Constant before/after differs by at most</source>
        <translation>前后仪器常数互差不超过</translation>
    </message>
    <message>
        <source>Two orientations of a line differ by at most</source>
        <translation>同一边两次定向互差不超过</translation>
    </message>
    <message>
        <source>Job name: enter a name.</source>
        <translation>任务名称：请输入名称。</translation>
    </message>
    <message>
        <source>Procedure: %1</source>
        <translation>程序：%1</translation>
    </message>
    <message>
        <source>Run spread limit</source>
        <translation>测回互差限差</translation>
    </message>
    <message>
        <source>Mean error limit</source>
        <translation>中误差限差</translation>
    </message>
    <message>
        <source>Drift limit</source>
        <translation>常数变化限差</translation>
    </message>
    <message>
        <source>Independent orientations limit</source>
        <translation>独立定向互差限差</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
</context>
<context>
    <name>nf::ui::LivePlotsPanel</name>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>Gyro rate</source>
        <translation>陀螺角速度</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>gyro</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source>Table angle</source>
        <translation>转台角度</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>encoder</source>
        <translation>编码器</translation>
    </message>
    <message>
        <source>Table rate</source>
        <translation>转台转速</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>°/h</source>
        <translation>°/h</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Azimuth convergence</source>
        <translation>方位角收敛</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>方位角</translation>
    </message>
    <message>
        <source>±1σ</source>
        <translation>±1σ</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Freeze the plots (the session goes on)</source>
        <translation>冻结曲线（测量继续进行）</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>重置缩放</translation>
    </message>
    <message>
        <source>Follow the data again (the mouse wheel zooms the time axis)</source>
        <translation>重新跟随数据（鼠标滚轮缩放时间轴）</translation>
    </message>
    <message>
        <source>mil</source>
        <translation>mil</translation>
    </message>
    <message>
        <source>gon</source>
        <translation>gon</translation>
    </message>
    <message>
        <source>mil (6000)</source>
        <translation>mil（6000）</translation>
    </message>
</context>
<context>
    <name>nf::ui::MainWindow</name>
    <message>
        <source>Instrument error</source>
        <translation>仪器错误</translation>
    </message>
    <message>
        <source>Archive error</source>
        <translation>存档错误</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>存档</translation>
    </message>
    <message>
        <source>The archive cannot be opened, so sessions will not be stored:
%1</source>
        <translation>无法打开存档，测量将不会被保存：
%1</translation>
    </message>
    <message>
        <source>About North Finder</source>
        <translation>关于寻北仪</translation>
    </message>
    <message>
        <source>&lt;b&gt;North Finder&lt;/b&gt; %1&lt;br&gt;Operator software of a rate-biased ring-laser-gyro north finder on a continuously rotating turntable.</source>
        <translation>&lt;b&gt;寻北仪&lt;/b&gt; %1&lt;br&gt;连续旋转转台上的速率偏频环形激光陀螺寻北仪操作软件。</translation>
    </message>
    <message>
        <source>North Finder</source>
        <translation>寻北仪</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>测量</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation>连接(&amp;C)…</translation>
    </message>
    <message>
        <source>Choose the instrument&apos;s serial ports, or the simulator (Ctrl+K)</source>
        <translation>选择仪器的串口或模拟器（Ctrl+K）</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>断开(&amp;D)</translation>
    </message>
    <message>
        <source>Load &amp;calibration…</source>
        <translation>加载标定(&amp;C)…</translation>
    </message>
    <message>
        <source>Load the turntable&apos;s angle-error calibration (JSON or a CSV curve) (Ctrl+L)</source>
        <translation>加载转台测角误差标定（JSON 或 CSV 曲线）（Ctrl+L）</translation>
    </message>
    <message>
        <source>&amp;Export session</source>
        <translation>导出测量(&amp;E)</translation>
    </message>
    <message>
        <source>PDF report…</source>
        <translation>PDF 报告…</translation>
    </message>
    <message>
        <source>CSV summary…</source>
        <translation>CSV 摘要…</translation>
    </message>
    <message>
        <source>JSON…</source>
        <translation>JSON…</translation>
    </message>
    <message>
        <source>Raw samples (CSV)…</source>
        <translation>原始采样（CSV）…</translation>
    </message>
    <message>
        <source>Export the selected (or last) session as a PDF report (Ctrl+E)</source>
        <translation>将所选（或最近一次）测量导出为 PDF 报告（Ctrl+E）</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>设置(&amp;S)…</translation>
    </message>
    <message>
        <source>Units, language, site, instrument profile, archive location</source>
        <translation>单位、语言、站点、仪器参数、存档位置</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>测量(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Find North</source>
        <translation>寻北(&amp;F)</translation>
    </message>
    <message>
        <source>Start a north-finding session (F5)</source>
        <translation>开始一次寻北测量（F5）</translation>
    </message>
    <message>
        <source>&amp;Abort</source>
        <translation>中止(&amp;A)</translation>
    </message>
    <message>
        <source>Stop the table and end the session; its data are kept (Esc)</source>
        <translation>停止转台并结束测量；数据会保留（Esc）</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>Azimuth &amp;unit</source>
        <translation>方位角单位(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Archive</source>
        <translation>存档(&amp;A)</translation>
    </message>
    <message>
        <source>Show or hide the archive of sessions (Ctrl+Shift+A)</source>
        <translation>显示或隐藏测量存档（Ctrl+Shift+A）</translation>
    </message>
    <message>
        <source>&amp;Pause plots</source>
        <translation>暂停曲线(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>关于(&amp;A)</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <source>Preparing</source>
        <translation>准备中</translation>
    </message>
    <message>
        <source>Spinning up</source>
        <translation>转台加速</translation>
    </message>
    <message>
        <source>Settling</source>
        <translation>稳定中</translation>
    </message>
    <message>
        <source>Acquiring</source>
        <translation>采集中</translation>
    </message>
    <message>
        <source>Reversing</source>
        <translation>换向中</translation>
    </message>
    <message>
        <source>Spinning down</source>
        <translation>转台减速</translation>
    </message>
    <message>
        <source>Computing</source>
        <translation>计算中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Find North</source>
        <translation>寻北</translation>
    </message>
    <message>
        <source>Start a north-finding session with these settings (F5)</source>
        <translation>按这些设置开始一次寻北测量（F5）</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>正在连接…</translation>
    </message>
    <message>
        <source>%p %</source>
        <translation>%p %</translation>
    </message>
    <message>
        <source>Start cancelled</source>
        <translation>已取消开始</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>Simulator connected</source>
        <translation>模拟器已连接</translation>
    </message>
    <message>
        <source>Instrument connected</source>
        <translation>仪器已连接</translation>
    </message>
    <message>
        <source>Not connected: %1</source>
        <translation>未连接：%1</translation>
    </message>
    <message>
        <source>frames %1 · CRC errors %2 · gaps %3 · lost %4</source>
        <translation>帧 %1 · CRC 错误 %2 · 间断 %3 · 丢失 %4</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1 — %2:%3 left</source>
        <translation>%1 — 剩余 %2:%3</translation>
    </message>
    <message>
        <source>Session failed</source>
        <translation>测量失败</translation>
    </message>
    <message>
        <source>The session failed: %1
Its data are kept in the archive.</source>
        <translation>测量失败：%1
其数据已保存在存档中。</translation>
    </message>
    <message>
        <source>Calibration loaded: %1</source>
        <translation>已加载标定：%1</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>The archive cannot be opened:
%1</source>
        <translation>无法打开存档：
%1</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>There is no session to export yet: run one, or select sessions in the archive.</source>
        <translation>还没有可导出的测量：请先进行一次测量，或在存档中选择测量。</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>退出</translation>
    </message>
    <message>
        <source>A session is running. Abort it and quit? Its data are kept in the archive.</source>
        <translation>寻北测量正在进行。中止并退出吗？其数据会保存在存档中。</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>Calibrate &amp;turntable…</source>
        <translation>标定转台(&amp;T)…</translation>
    </message>
    <message>
        <source>Measure the turntable&apos;s periodic angle error with the gyro (CW and CCW turns)</source>
        <translation>用陀螺测量转台的周期性测角误差（顺时针和逆时针转动）</translation>
    </message>
    <message>
        <source>&amp;Error budget…</source>
        <translation>误差预算(&amp;E)…</translation>
    </message>
    <message>
        <source>Predicted contribution of each error source for the current set-up</source>
        <translation>当前配置下各误差源的预测贡献</translation>
    </message>
    <message>
        <source>Calibrate turntable</source>
        <translation>标定转台</translation>
    </message>
    <message>
        <source>Connect the instrument (or the simulator) first.</source>
        <translation>请先连接仪器（或模拟器）。</translation>
    </message>
    <message>
        <source>A session is running.</source>
        <translation>寻北测量正在进行。</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Compensated with %1.</source>
        <translation>已用%1补偿。</translation>
    </message>
    <message>
        <source>Uncompensated: the encoder&apos;s periodic error is %1.</source>
        <translation>未补偿：编码器周期性误差%1。</translation>
    </message>
    <message>
        <source>the simulator&apos;s</source>
        <translation>取模拟器的值</translation>
    </message>
    <message>
        <source>unknown without a calibration and not counted</source>
        <translation>在没有标定时未知，未计入</translation>
    </message>
    <message>
        <source>Gyro and turntable error figures: the simulator&apos;s.</source>
        <translation>陀螺和转台误差指标：取模拟器的值。</translation>
    </message>
    <message>
        <source>Gyro and turntable error figures beyond the profile&apos;s ARW are not known and count as zero.</source>
        <translation>除仪器参数中的角随机游走外，陀螺和转台误差指标未知，按零计。</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>使用手册(&amp;M)</translation>
    </message>
    <message>
        <source>Keyboard &amp;shortcuts</source>
        <translation>键盘快捷键(&amp;S)</translation>
    </message>
    <message>
        <source>Characterise &amp;gyro…</source>
        <translation>陀螺表征(&amp;G)…</translation>
    </message>
    <message>
        <source>Allan deviation of the gyro from long recordings; store its noise figures in the instrument profile</source>
        <translation>由较长的记录计算陀螺的阿伦标准差；将其噪声指标保存到仪器配置</translation>
    </message>
    <message>
        <source>Gyro figures: the characterisation of %1; turntable figures beyond the calibration count as zero.</source>
        <translation>陀螺指标：%1 的表征结果；标定以外的转台指标按零计。</translation>
    </message>
    <message>
        <source>Settings not saved: %1</source>
        <translation>设置未保存：%1</translation>
    </message>
</context>
<context>
    <name>nf::ui::OfficeFields</name>
    <message>
        <source>Office archive (PostgreSQL)</source>
        <translation>办公室存档（PostgreSQL）</translation>
    </message>
    <message>
        <source>&amp;Host:</source>
        <translation>主机(&amp;H)：</translation>
    </message>
    <message>
        <source>server name, address or socket directory</source>
        <translation>服务器名称、地址或套接字目录</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>端口(&amp;O)：</translation>
    </message>
    <message>
        <source>&amp;Database:</source>
        <translation>数据库(&amp;D)：</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>用户(&amp;U)：</translation>
    </message>
    <message>
        <source>your login name</source>
        <translation>您的登录名</translation>
    </message>
    <message>
        <source>The password is not stored here: put it in ~/.pgpass (one line host:port:database:user:password, readable by you only).</source>
        <translation>密码不保存在此处：请写入 ~/.pgpass（一行 host:port:database:user:password，仅您本人可读）。</translation>
    </message>
    <message>
        <source>Office archive: enter the server&apos;s host.</source>
        <translation>办公室存档：请输入服务器主机。</translation>
    </message>
    <message>
        <source>Office archive: enter the database.</source>
        <translation>办公室存档：请输入数据库。</translation>
    </message>
    <message>
        <source>Office archive: a database name has no &apos;/&apos;.</source>
        <translation>办公室存档：数据库名称不能包含 &apos;/&apos;。</translation>
    </message>
</context>
<context>
    <name>nf::ui::OfficeMenu</name>
    <message>
        <source>Push to office archive</source>
        <translation>推送到办公室存档</translation>
    </message>
    <message>
        <source>The push stopped: %1

Sent before that: %2</source>
        <translation>推送已停止：%1

此前已发送：%2</translation>
    </message>
    <message>
        <source>&amp;Office archive</source>
        <translation>办公室存档(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Push to office archive…</source>
        <translation>推送到办公室存档(&amp;P)…</translation>
    </message>
    <message>
        <source>Send the sessions, results and jobs the office archive lacks (the server of Settings &gt; Archive; the password from ~/.pgpass)</source>
        <translation>发送办公室存档尚缺的测量、结果和作业（服务器见 设置 &gt; 存档；密码取自 ~/.pgpass）</translation>
    </message>
    <message>
        <source>&amp;Open office archive…</source>
        <translation>打开办公室存档(&amp;O)…</translation>
    </message>
    <message>
        <source>Browse the office archive, read-only</source>
        <translation>只读浏览办公室存档</translation>
    </message>
    <message>
        <source>Office archive</source>
        <translation>办公室存档</translation>
    </message>
    <message>
        <source>No office archive is set up (%1). Enter its server in Settings &gt; Archive.</source>
        <translation>尚未设置办公室存档（%1）。请在 设置 &gt; 存档 中填写其服务器。</translation>
    </message>
    <message>
        <source>%1 sessions (%2 samples), %3 results and %4 jobs sent; %5 sessions were there already; %6 still running, not sent.</source>
        <translation>已发送 %1 个测量（%2 个采样）、%3 个结果和 %4 个作业；%5 个测量已在服务器上；%6 个仍在记录中，未发送。</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>正在连接 %1…</translation>
    </message>
    <message>
        <source>Office archive — %1 (read-only)</source>
        <translation>办公室存档 — %1（只读）</translation>
    </message>
</context>
<context>
    <name>nf::ui::ReprocessDialog</name>
    <message>
        <source>Reprocess session</source>
        <translation>重新处理测量</translation>
    </message>
    <message>
        <source>Run the estimator again over the raw samples of %1. The result is added to the session; earlier results are kept.</source>
        <translation>对%1的原始采样重新运行估计器。结果将添加到该测量中；之前的结果会保留。</translation>
    </message>
    <message>
        <source>Compensate the encoder with the current calibration (%1)</source>
        <translation>用当前标定（%1）补偿编码器</translation>
    </message>
    <message>
        <source>Compensate the encoder (no calibration is loaded)</source>
        <translation>补偿编码器（未加载标定）</translation>
    </message>
    <message>
        <source>Remove the turntable&apos;s periodic angle error f(α) before the fit.</source>
        <translation>拟合前去除转台的周期性测角误差 f(α)。</translation>
    </message>
    <message>
        <source>Load a turntable calibration first (Calibration menu).</source>
        <translation>请先加载转台标定（标定菜单）。</translation>
    </message>
    <message>
        <source>Whole turns only</source>
        <translation>仅用整圈</translation>
    </message>
    <message>
        <source>Use only whole turns of each direction: higher encoder harmonics then cancel.</source>
        <translation>每个方向只用整圈数据：编码器的高次谐波随之抵消。</translation>
    </message>
    <message>
        <source>Fit a linear gyro drift</source>
        <translation>拟合陀螺线性漂移</translation>
    </message>
    <message>
        <source>Add a bias-drift column to the fit (for long sessions with a drifting gyro); costs some precision.</source>
        <translation>在拟合中加入零偏漂移列（适用于陀螺有漂移的长时间测量）；会损失一些精度。</translation>
    </message>
    <message>
        <source>Fit a constant gyro bias</source>
        <translation>拟合陀螺常值零偏</translation>
    </message>
    <message>
        <source>The constant column absorbs gyro bias, scale-factor and tilt errors. Leave it on unless you know why not.</source>
        <translation>常数列吸收陀螺零偏、标度因数和倾角误差。除非确有理由，否则请保持开启。</translation>
    </message>
    <message>
        <source>Reprocess</source>
        <translation>重新处理</translation>
    </message>
</context>
<context>
    <name>nf::ui::ResultPanel</name>
    <message>
        <source>Azimuth of the reference direction (true north = 0)</source>
        <translation>基准方向的方位角（真北 = 0）</translation>
    </message>
    <message>
        <source>Quality checks</source>
        <translation>质量检查</translation>
    </message>
    <message>
        <source>± %1 (1σ)</source>
        <translation>± %1 (1σ)</translation>
    </message>
    <message>
        <source>Compensated: %1 ± %2
Uncompensated: %3 ± %4</source>
        <translation>已补偿：%1 ± %2
未补偿：%3 ± %4</translation>
    </message>
    <message>
        <source>Done: %1 turns, %2 s acquired%3</source>
        <translation>完成：%1 圈，已采集 %2 s%3</translation>
    </message>
    <message>
        <source>, compensated</source>
        <translation>，已补偿</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Provisional (still acquiring): %1 turns so far</source>
        <translation>临时结果（仍在采集）：目前 %1 圈</translation>
    </message>
    <message>
        <source>No result yet: connect the instrument and press Find North.</source>
        <translation>尚无结果：请连接仪器并按“寻北”。</translation>
    </message>
    <message>
        <source>Shown when the session ends.</source>
        <translation>测量结束时显示。</translation>
    </message>
    <message>
        <source>± %1 (1σ) — incomplete session, not a valid result</source>
        <translation>± %1 (1σ) — 测量不完整，不是有效结果</translation>
    </message>
    <message>
        <source>No result yet: press Find North.</source>
        <translation>尚无结果：请按“寻北”。</translation>
    </message>
</context>
<context>
    <name>nf::ui::SessionPanel</name>
    <message>
        <source>Site:</source>
        <translation>站点：</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>纬度：</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>时长：</translation>
    </message>
    <message>
        <source>Expected 1σ:</source>
        <translation>预期 1σ：</translation>
    </message>
    <message>
        <source>Table rate:</source>
        <translation>转台转速：</translation>
    </message>
    <message>
        <source>Station:</source>
        <translation>测站：</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>操作员：</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>备注：</translation>
    </message>
    <message>
        <source>site name</source>
        <translation>站点名称</translation>
    </message>
    <message>
        <source>e.g. 30.5 or 30°30&apos;00&quot;N</source>
        <translation>例如 30.5 或 30°30&apos;00&quot;N</translation>
    </message>
    <message>
        <source>Geodetic latitude of the site: decimal degrees or degrees, minutes, seconds; N/S or a sign.</source>
        <translation>站点的大地纬度：十进制度或度分秒；用 N/S 或正负号表示南北。</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <source>Acquisition time. Longer sessions are more precise: sigma falls as 1/sqrt(T).</source>
        <translation>采集时间。测量时间越长越精确：σ 按 1/√T 下降。</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Turntable rate during acquisition (the paper uses 10 °/s).</source>
        <translation>采集期间的转台转速（论文中为 10 °/s）。</translation>
    </message>
    <message>
        <source>Reversal (half the time each way, combined)</source>
        <translation>正反转（每个方向各一半时间，合并解算）</translation>
    </message>
    <message>
        <source>Turn one way, then the other, and combine: cancels the encoder&apos;s first harmonic and a gyro/encoder latency without any calibration.</source>
        <translation>先朝一个方向转，再朝另一个方向转，然后合并：无需标定即可抵消编码器的一次谐波及陀螺/编码器延迟。</translation>
    </message>
    <message>
        <source>Compensate the turntable angle error</source>
        <translation>补偿转台测角误差</translation>
    </message>
    <message>
        <source>Remove the loaded calibration&apos;s periodic angle error f(α) from the encoder angles. Both results are shown.</source>
        <translation>从编码器角度中去除已加载标定的周期性测角误差 f(α)。两个结果都会显示。</translation>
    </message>
    <message>
        <source>station or mark id (optional)</source>
        <translation>测站或标志编号（可选）</translation>
    </message>
    <message>
        <source>your name (optional)</source>
        <translation>您的姓名（可选）</translation>
    </message>
    <message>
        <source>No calibration loaded (File ▸ Load calibration)</source>
        <translation>未加载标定（文件 ▸ 加载标定）</translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>标定：%1</translation>
    </message>
    <message>
        <source>± %1
(Cramér–Rao, ARW %2 °/√h)</source>
        <translation>± %1
（克拉美-罗界，角随机游走 %2 °/√h）</translation>
    </message>
    <message>
        <source>unknown: set the gyro&apos;s ARW in Settings ▸ Instrument</source>
        <translation>未知：请在 设置 ▸ 仪器 中设置陀螺的角随机游走</translation>
    </message>
    <message>
        <source>enter the latitude</source>
        <translation>请输入纬度</translation>
    </message>
    <message>
        <source>Latitude: enter the site&apos;s latitude</source>
        <translation>纬度：请输入站点纬度</translation>
    </message>
    <message>
        <source>Latitude: %1</source>
        <translation>纬度：%1</translation>
    </message>
    <message>
        <source>Latitude: north finding needs |latitude| below 89° (the horizontal Earth rate vanishes at the poles)</source>
        <translation>纬度：寻北要求 |纬度| 小于 89°（在两极地球自转角速度的水平分量为零）</translation>
    </message>
    <message>
        <source>North finding needs a latitude below 89° (the horizontal Earth rate vanishes at the poles).</source>
        <translation>寻北要求纬度小于 89°（在两极地球自转角速度的水平分量为零）。</translation>
    </message>
</context>
<context>
    <name>nf::ui::SettingsDialog</name>
    <message>
        <source> (west)</source>
        <translation>（西）</translation>
    </message>
    <message>
        <source> (east)</source>
        <translation>（东）</translation>
    </message>
    <message>
        <source>not a number (use &apos;.&apos; as the decimal point)</source>
        <translation>不是数字（请用“.”作小数点）</translation>
    </message>
    <message>
        <source>not a whole number</source>
        <translation>不是整数</translation>
    </message>
    <message>
        <source>Archive location</source>
        <translation>存档位置</translation>
    </message>
    <message>
        <source>Session archive (*.sqlite)</source>
        <translation>测量存档 (*.sqlite)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>站点</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>存档</translation>
    </message>
    <message>
        <source>Angle &amp;unit:</source>
        <translation>角度单位(&amp;U)：</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>Applied as soon as you press OK</source>
        <translation>按“确定”后立即生效</translation>
    </message>
    <message>
        <source>Site &amp;name:</source>
        <translation>站点名称(&amp;N)：</translation>
    </message>
    <message>
        <source>&amp;Latitude:</source>
        <translation>纬度(&amp;L)：</translation>
    </message>
    <message>
        <source>L&amp;ongitude:</source>
        <translation>经度(&amp;O)：</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>高程(&amp;H)：</translation>
    </message>
    <message>
        <source>Angles accept decimal degrees or degrees, minutes and seconds; N/S and E/W may follow. This site is preselected for new sessions.</source>
        <translation>角度可输入十进制度或度分秒，后面可跟 N/S 和 E/W。新测量将预先选用此站点。</translation>
    </message>
    <message>
        <source>Gyro &amp;tilt θ (°):</source>
        <translation>陀螺倾角 θ (°)(&amp;T)：</translation>
    </message>
    <message>
        <source>&amp;Scale factor (″/pulse):</source>
        <translation>标度因数 (″/脉冲)(&amp;S)：</translation>
    </message>
    <message>
        <source>&amp;ARW (°/√h):</source>
        <translation>角随机游走 (°/√h)(&amp;A)：</translation>
    </message>
    <message>
        <source>Angle random walk of the gyro: sets the expected 1σ for a session length</source>
        <translation>陀螺的角随机游走：决定给定测量时长的预期 1σ</translation>
    </message>
    <message>
        <source>Encoder &amp;counts per turn:</source>
        <translation>编码器每圈计数(&amp;C)：</translation>
    </message>
    <message>
        <source>Sa&amp;mple rate (Hz):</source>
        <translation>采样率 (Hz)(&amp;M)：</translation>
    </message>
    <message>
        <source>Table &amp;rate (°/s):</source>
        <translation>转台转速 (°/s)(&amp;R)：</translation>
    </message>
    <message>
        <source>Archive &amp;file:</source>
        <translation>存档文件(&amp;F)：</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>浏览(&amp;B)…</translation>
    </message>
    <message>
        <source>&amp;Default</source>
        <translation>默认(&amp;D)</translation>
    </message>
    <message>
        <source>Sessions are recorded in this file. Sessions already recorded stay in the previous file; a new file is created when it does not exist.</source>
        <translation>测量记录在此文件中。已记录的测量保留在之前的文件中；文件不存在时会新建。</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>确定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>e.g. 30.5, 30°30&apos;00&quot;N or 30 30 0</source>
        <translation>例如 30.5、30°30&apos;00&quot;N 或 30 30 0</translation>
    </message>
    <message>
        <source>e.g. 114.3, 114°18&apos;E or -0.5</source>
        <translation>例如 114.3、114°18&apos;E 或 -0.5</translation>
    </message>
    <message>
        <source>Draw the plots with &amp;OpenGL (after a restart)</source>
        <translation>用 OpenGL 绘制曲线(&amp;O)（重启后生效）</translation>
    </message>
    <message>
        <source>Only with a hardware OpenGL driver: a software one (virtual machines, remote desktops) costs far more CPU than the default drawing</source>
        <translation>仅适用于硬件 OpenGL 驱动：软件驱动（虚拟机、远程桌面）比默认绘制方式占用多得多的 CPU</translation>
    </message>
    <message>
        <source>Position from &amp;GNSS…</source>
        <translation>从 GNSS 获取位置(&amp;G)…</translation>
    </message>
</context>
<context>
    <name>nf::ui::StationFields</name>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>高程 (m)</translation>
    </message>
    <message>
        <source>Easting E (m)</source>
        <translation>东坐标 E (m)</translation>
    </message>
    <message>
        <source>Northing N (m)</source>
        <translation>北坐标 N (m)</translation>
    </message>
    <message>
        <source>CRS code</source>
        <translation>坐标系代码</translation>
    </message>
    <message>
        <source>Central meridian</source>
        <translation>中央子午线</translation>
    </message>
    <message>
        <source>no position</source>
        <translation>无位置</translation>
    </message>
    <message>
        <source>latitude, longitude</source>
        <translation>纬度、经度</translation>
    </message>
    <message>
        <source>grid easting, northing</source>
        <translation>平面坐标 东、北</translation>
    </message>
    <message>
        <source>CRS code (EPSG)</source>
        <translation>坐标系代码（EPSG）</translation>
    </message>
    <message>
        <source>custom central meridian</source>
        <translation>自定义中央子午线</translation>
    </message>
    <message>
        <source>%1 name: enter a name.</source>
        <translation>%1名称：请输入名称。</translation>
    </message>
    <message>
        <source>%1 %2: %3</source>
        <translation>%1%2：%3</translation>
    </message>
    <message>
        <source>not a number (found &quot;%1&quot;)</source>
        <translation>不是数字（输入为“%1”）</translation>
    </message>
    <message>
        <source>height</source>
        <translation>高程</translation>
    </message>
    <message>
        <source>latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>easting</source>
        <translation>东坐标</translation>
    </message>
    <message>
        <source>northing</source>
        <translation>北坐标</translation>
    </message>
    <message>
        <source>enter a code such as EPSG:4547.</source>
        <translation>请输入代码，例如 EPSG:4547。</translation>
    </message>
    <message>
        <source>central meridian</source>
        <translation>中央子午线</translation>
    </message>
    <message>
        <source>Map grid</source>
        <translation>平面坐标系</translation>
    </message>
    <message>
        <source>Position from GNSS…</source>
        <translation>从 GNSS 获取位置…</translation>
    </message>
</context>
<context>
    <name>nf::ui::UnitLabels</name>
    <message>
        <source>Degrees (°)</source>
        <translation>度 (°)</translation>
    </message>
    <message>
        <source>Degrees, minutes, seconds</source>
        <translation>度分秒</translation>
    </message>
    <message>
        <source>Mils (6400 per turn)</source>
        <translation>密位（每圈 6400）</translation>
    </message>
    <message>
        <source>Gons (400 per turn)</source>
        <translation>冈（每圈 400）</translation>
    </message>
    <message>
        <source>Arcseconds</source>
        <translation>角秒</translation>
    </message>
    <message>
        <source>Radians</source>
        <translation>弧度</translation>
    </message>
    <message>
        <source>Mils (6000 per turn)</source>
        <translation>密位（每圈 6000）</translation>
    </message>
</context>
</TS>
